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
out vec3 vObj;
out vec3 nObj;
out vec3 ka;
out vec3 kd;
out vec3 ks;
out float shin;
void main()
{
    vObj = (TG * vec4(vertex, 1.0)).xyz;
    nObj = normalize(mat3(transpose(inverse(TG))) * normal);
    ka = matamb; kd = matdiff; ks = matspec; shin = matshin;
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
