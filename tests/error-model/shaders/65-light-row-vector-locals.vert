#version 330 core

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj, view, TG;
uniform vec3 posFoco;       // posicion del foco en SCA
uniform vec3 colorFoco;
uniform vec3 luzAmbiente;

out vec3 fcolor;

void main()
{
    vec4 pos = view * TG * vec4(vertex, 1.0);
    mat3 normalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 n = normalize(normalMatrix * normal);
    vec3 luz = (vec4(posFoco, 1.0) * view).xyz;
    vec3 l = normalize(luz - pos.xyz);
    vec3 v = normalize(-pos.xyz);
    vec3 r = reflect(-l, n);

    float difuso = max(dot(n, l), 0.0);
    float especular = 0.0;
    if (difuso > 0.0 && matshin > 0.0)
        especular = pow(max(dot(r, v), 0.0), matshin);

    vec3 ambiente = luzAmbiente * matamb;
    vec3 colorDifuso = colorFoco * matdiff * difuso;
    vec3 colorEspecular = colorFoco * matspec * especular;
    fcolor = ambiente + colorDifuso + colorEspecular;
    gl_Position = proj * pos;
}
