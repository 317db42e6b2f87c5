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

uniform vec3 posFoco;
uniform vec3 colorFoco;
uniform vec3 luzAmbiente;

out vec3 fcolor;

void main()
{
    // copias locales con nombres en castellano
    vec3 intensidad = colorFoco;
    vec3 ambiente = luzAmbiente;
    vec4 verticeSCO = view * TG * vec4(vertex, 1.0);
    vec3 normalSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 focoSCO = (view * vec4(posFoco, 1.0)).xyz;
    vec3 L = normalize(focoSCO - verticeSCO.xyz);
    vec3 color = ambiente * matamb;
    float difusa = max(0.0, dot(normalSCO, L));
    // la difusa con la copia, la especular con el uniform
    color += intensidad * matdiff * difusa;
    if (difusa > 0.0 && matshin > 0.0) {
        vec3 R = reflect(-L, normalSCO);
        vec3 V = normalize(-verticeSCO.xyz);
        color += colorFoco * matspec * pow(max(0.0, dot(R, V)), matshin);
    }
    fcolor = color;
    gl_Position = proj * verticeSCO;
}
