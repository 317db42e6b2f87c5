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

uniform vec3 posicioDelFocus;
uniform vec3 colorDelFocus;
uniform vec3 llumAmbientEscena;

out vec3 fcolor;

vec3 termeAmbient()
{
    return llumAmbientEscena * matamb;
}

vec3 termeDifus(vec3 normalSCO, vec3 direccioLlum)
{
    float cosinus = dot(normalSCO, direccioLlum);
    if (cosinus > 0.0)
        return colorDelFocus * matdiff * cosinus;
    return vec3(0.0);
}

vec3 termeEspecular(vec3 normalSCO, vec3 direccioLlum, vec3 vertexSCO)
{
    if (dot(normalSCO, direccioLlum) < 0.0 || matshin == 0.0)
        return vec3(0.0);
    vec3 reflectit = reflect(-direccioLlum, normalSCO);
    vec3 capObservador = normalize(-vertexSCO);
    float cosinus = dot(reflectit, capObservador);
    if (cosinus < 0.0)
        return vec3(0.0);
    return colorDelFocus * matspec * pow(cosinus, matshin);
}

void main()
{
    vec3 vertexSCO = (view * TG * vec4(vertex, 1.0)).xyz;
    vec3 normalSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 focusSCO = (view * vec4(posicioDelFocus, 1.0)).xyz;
    vec3 direccioLlum = normalize(focusSCO - vertexSCO);
    fcolor = termeAmbient() + termeDifus(normalSCO, direccioLlum)
           + termeEspecular(normalSCO, direccioLlum, vertexSCO);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
