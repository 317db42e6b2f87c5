#version 330 core

layout (location = 0) in vec3 vertex;
layout (location = 1) in vec3 normal;
layout (location = 2) in vec3 matamb;
layout (location = 3) in vec3 matdiff;
layout (location = 4) in vec3 matspec;
layout (location = 5) in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

out vec4 posEye;
out vec3 nEye;
flat out vec3 ka;
flat out vec3 kd;
flat out vec3 ks;
flat out float shininess;

void main()
{
    mat4 modelView = view * TG;
    posEye = modelView * vec4(vertex, 1.0);
    nEye = normalize(mat3(transpose(inverse(modelView))) * normal);
    ka = matamb; kd = matdiff; ks = matspec; shininess = matshin;
    gl_Position = proj * posEye;
}
