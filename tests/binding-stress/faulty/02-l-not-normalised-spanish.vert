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

vec3 Lambert(vec3 normalSCO, vec3 L)
{
    vec3 resultado = luzAmbiente * matamb;
    if (dot(L, normalSCO) > 0.0)
        resultado += colorFoco * matdiff * dot(L, normalSCO);
    return resultado;
}

vec3 Phong(vec3 normalSCO, vec3 L, vec4 verticeSCO)
{
    vec3 resultado = Lambert(normalSCO, L);
    if (dot(normalSCO, L) < 0.0 || matshin == 0.0)
        return resultado;
    vec3 R = reflect(-L, normalSCO);
    vec3 V = normalize(-verticeSCO.xyz);
    if (dot(R, V) < 0.0)
        return resultado;
    return resultado + colorFoco * matspec * pow(dot(R, V), matshin);
}

void main()
{
    vec3 normalSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec4 verticeSCO = view * TG * vec4(vertex, 1.0);
    vec4 focoSCO = view * vec4(posFoco, 1.0);
    vec3 L = focoSCO.xyz - verticeSCO.xyz;      // falta normalizar
    fcolor = Phong(normalSCO, L, verticeSCO);
    gl_Position = proj * verticeSCO;
}
