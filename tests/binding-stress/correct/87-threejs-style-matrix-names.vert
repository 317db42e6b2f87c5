#version 330 core

in vec3 position;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 projectionMatrix;
uniform mat4 modelViewMatrix;   // viewMatrix * modelMatrix
uniform mat4 viewMatrix;
uniform mat3 normalMatrix;      // inverse transpose of the upper 3x3 of modelViewMatrix

uniform vec3 lightPosition;     // world space
uniform vec3 lightColor;
uniform vec3 ambientLightColor;

out vec3 vColor;

void main()
{
    vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
    vec3 N = normalize(normalMatrix * normal);
    vec3 L = normalize((viewMatrix * vec4(lightPosition, 1.0)).xyz - mvPosition.xyz);
    vec3 V = normalize(-mvPosition.xyz);

    float NdotL = dot(N, L);
    vec3 color = ambientLightColor * matamb + lightColor * matdiff * max(NdotL, 0.0);
    if (NdotL >= 0.0 && matshin > 0.0)
        color += lightColor * matspec * pow(max(dot(reflect(-L, N), V), 0.0), matshin);

    vColor = color;
    gl_Position = projectionMatrix * mvPosition;
}
