// Phong shading written as an OpenGL 2 course would write it (GLSL 1.10,
// no #version): shaderlab translates it to GLSL 4.50 and fills the
// fixed-function state from the preset. The vertex stage hands the
// eye-space normal and position to phong.frag.

varying vec3 eyeNormal;
varying vec3 eyePosition;

void main()
{
    eyeNormal = gl_NormalMatrix * gl_Normal;
    eyePosition = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = ftransform();
}
