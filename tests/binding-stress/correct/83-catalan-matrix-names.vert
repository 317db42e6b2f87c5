#version 330 core

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 matriuProjeccio;
uniform mat4 matriuVista;
uniform mat4 transformacio;

uniform vec3 focus;         // posició del focus, SCA
uniform vec3 colorLlum;
uniform vec3 llumAmbient;

out vec3 colorVertex;

vec3 Lambert(vec3 NormSCO, vec3 L)
{
    vec3 colRes = llumAmbient * matamb;
    if (dot(L, NormSCO) > 0)
        colRes = colRes + colorLlum * matdiff * dot(L, NormSCO);
    return colRes;
}

vec3 Phong(vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert(NormSCO, L);
    if (dot(NormSCO, L) < 0)
        return colRes;
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    if ((dot(R, V) < 0) || (matshin == 0))
        return colRes;
    return colRes + matspec * colorLlum * pow(max(0.0, dot(R, V)), matshin);
}

void main()
{
    mat4 modelVista = matriuVista * transformacio;
    vec3 NormSCO = normalize(inverse(transpose(mat3(modelVista))) * normal);
    vec4 vertexSCO = modelVista * vec4(vertex, 1.0);
    vec4 focusSCO = matriuVista * vec4(focus, 1.0);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);
    colorVertex = Phong(NormSCO, L, vertexSCO);
    gl_Position = matriuProjeccio * vertexSCO;
}
