#version 330 core

struct Light {
    vec3 position;   // world space
    vec3 colour;
};

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform Light light;
uniform vec3 llumAmbient;

out vec3 fcolor;

vec3 shade(vec3 N, vec3 L, vec3 P)
{
    vec3 c = vec3(0.0);
    float nl = dot(N, L);
    if (nl > 0.0)
        c += light.colour * matdiff * nl;
    if (nl >= 0.0 && matshin != 0.0) {
        float rv = dot(reflect(-L, N), normalize(-P));
        if (rv >= 0.0)
            c += light.colour * matspec * pow(rv, matshin);
    }
    return c;
}

void main()
{
    vec3 P = vec3(view * TG * vec4(vertex, 1.0));
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(vec3(view * vec4(light.position, 1.0)) - P);
    fcolor = shade(N, L, P);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
