#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;

struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};

struct Light {
    vec3 position;   // world space
    vec3 color;
};

uniform Material material;
uniform Light light;
uniform vec3 ambientLight;
uniform vec3 viewPos;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 LightingColor;

void main()
{
    vec3 Position = vec3(model * vec4(aPos, 1.0));
    vec3 Normal = normalize(mat3(transpose(inverse(model))) * aNormal);
    vec3 lightDir = normalize(light.position - Position);
    vec3 viewDir = normalize(viewPos - Position);

    vec3 ambient = ambientLight * material.ambient;
    float diff = max(dot(Normal, lightDir), 0.0);
    vec3 diffuse = light.color * (diff * material.diffuse);
    vec3 specular = vec3(0.0);
    if (dot(Normal, lightDir) >= 0.0 && material.shininess > 0.0) {
        float spec = pow(max(dot(viewDir, reflect(-lightDir, Normal)), 0.0), material.shininess);
        specular = light.color * (spec * material.specular);
    }
    LightingColor = ambient + diffuse + specular;
    gl_Position = projection * view * vec4(Position, 1.0);
}
