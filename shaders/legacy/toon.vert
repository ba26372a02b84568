// The toon shader's vertex stage in GLSL 1.10: the eye-space normal out.

varying vec3 eyeNormal;

void main()
{
    eyeNormal = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
