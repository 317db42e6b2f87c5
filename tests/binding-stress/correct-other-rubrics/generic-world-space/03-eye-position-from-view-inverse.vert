#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 LightingColor;

uniform vec3 lightPos;
uniform vec3 lightColor;
uniform vec3 ambientLight;

uniform vec3 materialAmbient;
uniform vec3 materialDiffuse;
uniform vec3 materialSpecular;
uniform float materialShininess;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

vec3 phongWorld(vec3 P, vec3 N, vec3 eye)
{
    vec3 L = normalize(lightPos - P);
    vec3 V = normalize(eye - P);
    vec3 c = ambientLight * materialAmbient + lightColor * materialDiffuse * max(dot(N, L), 0.0);
    if (dot(N, L) >= 0.0 && materialShininess > 0.0)
        c += lightColor * materialSpecular * pow(max(dot(reflect(-L, N), V), 0.0), materialShininess);
    return c;
}

void main()
{
    vec3 P = (model * vec4(aPos, 1.0)).xyz;
    vec3 N = normalize(transpose(inverse(mat3(model))) * aNormal);
    vec3 eye = inverse(view)[3].xyz;   // no viewPos uniform: the camera is where view sends the origin from
    LightingColor = phongWorld(P, N, eye);
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
