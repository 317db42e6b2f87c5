#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 vertexColor;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix;   // mat3(transpose(inverse(model))), computed once per object on the CPU

uniform vec3 lightPos;
uniform vec3 cameraPos;
uniform vec3 lightColor;
uniform vec3 ambientLightColor;

uniform vec3 ambientColor;
uniform vec3 diffuseColor;
uniform vec3 specularColor;
uniform float shininess;

void main()
{
    vec4 worldPos = model * vec4(aPos, 1.0);
    vec3 N = normalize(normalMatrix * aNormal);
    vec3 L = normalize(lightPos - worldPos.xyz);
    vec3 V = normalize(cameraPos - worldPos.xyz);
    float NdotL = dot(N, L);

    vec3 colour = ambientLightColor * ambientColor;
    if (NdotL > 0.0)
        colour += lightColor * diffuseColor * NdotL;
    if (NdotL >= 0.0 && shininess != 0.0) {
        float RdotV = dot(reflect(-L, N), V);
        if (RdotV >= 0.0)
            colour += lightColor * specularColor * pow(RdotV, shininess);
    }
    vertexColor = colour;
    gl_Position = projection * view * worldPos;
}
