#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec3 aAmbient;
layout (location = 3) in vec3 aDiffuse;
layout (location = 4) in vec3 aSpecular;
layout (location = 5) in float aShininess;

uniform mat4 projection;
uniform mat4 viewMatrix;
uniform mat4 modelMatrix;

uniform vec3 lightPos;       // world space
uniform vec3 lightColor;
uniform vec3 ambientColor;

out vec3 vertexColor;

void main()
{
    mat4 modelView = viewMatrix * modelMatrix;
    vec3 fragPos = vec3(modelView * vec4(aPos, 1.0));
    vec3 norm = normalize(mat3(modelView) * aNormal);
    vec3 lightPosView = vec3(viewMatrix * vec4(lightPos, 1.0));
    vec3 lightDir = normalize(lightPosView - fragPos);

    vec3 ambient = ambientColor * aAmbient;
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = diff * lightColor * aDiffuse;

    vec3 specular = vec3(0.0);
    if (dot(norm, lightDir) >= 0.0 && aShininess > 0.0) {
        vec3 viewDir = normalize(-fragPos);
        vec3 reflectDir = reflect(-lightDir, norm);
        float spec = pow(max(dot(viewDir, reflectDir), 0.0), aShininess);
        specular = spec * lightColor * aSpecular;
    }

    vertexColor = ambient + diffuse + specular;
    gl_Position = projection * modelView * vec4(aPos, 1.0);
}
