// Per-fragment Phong in GLSL 1.10: the three coefficients are loose
// uniforms (each a parameter of the pass, its range in the comment), the
// light and the material are OpenGL's gl_LightSource[0] and
// gl_FrontMaterial. Eye space throughout, the light's position a direction
// towards it (w = 0), as OpenGL keeps a directional light.

uniform float Ka; // ambient weight (0-1) @default(0.2)
uniform float Kd; // diffuse weight (0-1) @default(0.8)
uniform float Ks; // specular weight (0-1) @default(0.6)

varying vec3 eyeNormal;
varying vec3 eyePosition;

void main()
{
    vec3 n = normalize(eyeNormal);
    vec3 toLight = gl_LightSource[0].position.xyz;
    vec3 toEye = normalize(-eyePosition);
    float lambert = dot(n, toLight);

    vec3 ambient = Ka * gl_FrontMaterial.ambient.rgb * gl_LightSource[0].ambient.rgb;
    vec3 diffuse = Kd * gl_FrontMaterial.diffuse.rgb * gl_LightSource[0].diffuse.rgb * clamp(lambert, 0.0, 1.0);
    // No highlight on the side facing away from the light.
    float lobe = 0.0;
    if (lambert > 0.0)
        lobe = pow(clamp(dot(reflect(-toLight, n), toEye), 0.0, 1.0), gl_FrontMaterial.shininess);
    vec3 specular = Ks * gl_FrontMaterial.specular.rgb * gl_LightSource[0].specular.rgb * lobe;

    gl_FragColor = vec4(ambient + diffuse + specular, 1.0);
}
