#version 330 core

in vec3 vertex;
in vec3 normal;

in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

out vec4 vertexSCO;
out vec3 normalSCO;

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    normalSCO = NormalMatrix * normal;
    vertexSCO = view * TG * vec4(vertex, 1.0);
    gl_Position = proj * vertexSCO;
}
