#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

out vec3 LightingColor; // the lit colour, interpolated by the rasterizer (Gouraud shading)

uniform vec3 lightPos;   // world space
uniform vec3 viewPos;    // the camera, world space
uniform vec3 lightColor;
uniform vec3 ambientLight;

uniform vec3 materialAmbient;
uniform vec3 materialDiffuse;
uniform vec3 materialSpecular;
uniform float materialShininess;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

void main()
{
    gl_Position = projection * view * model * vec4(aPos, 1.0);

    // Gouraud shading, in world space
    vec3 Position = vec3(model * vec4(aPos, 1.0));
    vec3 Normal = mat3(transpose(inverse(model))) * aNormal;

    vec3 ambient = ambientLight * materialAmbient;

    vec3 norm = normalize(Normal);
    vec3 lightDir = normalize(lightPos - Position);
    float diff = max(dot(norm, lightDir), 0.0);
    vec3 diffuse = diff * lightColor * materialDiffuse;

    vec3 specular = vec3(0.0);
    vec3 viewDir = normalize(viewPos - Position);
    vec3 reflectDir = reflect(-lightDir, norm);
    if (dot(norm, lightDir) >= 0.0 && materialShininess > 0.0) {
        float spec = pow(max(dot(viewDir, reflectDir), 0.0), materialShininess);
        specular = materialSpecular * lightColor * spec;
    }

    LightingColor = ambient + diffuse + specular;
}
