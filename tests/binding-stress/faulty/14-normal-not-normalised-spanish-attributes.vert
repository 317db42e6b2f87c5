#version 330 core

in vec3 vertice;
in vec3 normalVertice;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proyeccion;
uniform mat4 vista;
uniform mat4 TG;

uniform vec3 posFoco;
uniform vec3 colorFoco;
uniform vec3 luzAmbiente;

out vec3 fcolor;

vec3 iluminacion(vec3 N, vec3 L, vec3 P)
{
    vec3 color = luzAmbiente * matamb;
    float difusa = dot(N, L);
    if (difusa > 0.0)
        color += colorFoco * matdiff * difusa;
    if (difusa >= 0.0 && matshin != 0.0) {
        float especular = dot(reflect(-L, N), normalize(-P));
        if (especular >= 0.0)
            color += colorFoco * matspec * pow(especular, matshin);
    }
    return color;
}

void main()
{
    vec3 P = (vista * TG * vec4(vertice, 1.0)).xyz;
    vec3 N = inverse(transpose(mat3(vista * TG))) * normalVertice;
    vec3 L = normalize((vista * vec4(posFoco, 1.0)).xyz - P);
    fcolor = iluminacion(N, L, P);
    gl_Position = proyeccion * vista * TG * vec4(vertice, 1.0);
}
