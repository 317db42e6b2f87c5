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

out vec3 vertSCO;
out vec3 NormSCO;
out vec3 ka;
out vec3 kd;
out vec3 ks;
out float n;

void main()
{
    mat3 NM = inverse(transpose(mat3(view * TG)));
    NormSCO = normalize(NM * normal);
    vertSCO = (view * TG * vec4(vertex, 1.0)).xyz;
    ka = matamb; kd = matdiff; ks = matspec; n = matshin;
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
