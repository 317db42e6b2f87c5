#version 330 core

#define POS_FOCUS vec3(3, 6, 6)

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

vec3 Phong(vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = llumAmbient * matamb;
    float NL = dot(NormSCO, L);
    if (NL > 0.0)
        colRes += colFocus * matdiff * NL;
    else
        return colRes;
    if (matshin == 0.0)
        return colRes;
    float RV = dot(reflect(-L, NormSCO), normalize(-vertSCO.xyz));
    if (RV < 0.0)
        return colRes;
    return colRes + matspec * colFocus * pow(RV, matshin);
}

void main()
{
    vec3 NormSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec4 focusSCO = view * vec4(POS_FOCUS, 1.0);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);
    fcolor = Phong(NormSCO, L, vertexSCO);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
