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

uniform vec3 lightPosition;     // world space
uniform vec3 lightIntensity;    // If
uniform vec3 ambientIntensity;  // Ia

out vec3 fcolor;

vec3 ambientTerm() { return ambientIntensity * matamb; }

vec3 diffuseTerm(vec3 n, vec3 l) { return lightIntensity * matdiff * max(dot(n, l), 0.0); }

vec3 specularTerm(vec3 n, vec3 l, vec3 v)
{
    if (matshin == 0.0 || dot(n, l) < 0.0) return vec3(0.0);
    return lightIntensity * matspec * pow(max(dot(reflect(-l, n), v), 0.0), matshin);
}

void main()
{
    vec4 eye = view * TG * vec4(vertex, 1.0);
    vec3 n = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 l = normalize((view * vec4(lightPosition, 1.0)).xyz - eye.xyz);
    vec3 v = normalize(-eye.xyz);
    fcolor = ambientTerm() + diffuseTerm(n, l) + specularTerm(n, l, v);
    gl_Position = proj * eye;
}
