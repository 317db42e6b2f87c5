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

uniform vec3 posFocus;     // world space (SCA)
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

vec3 Lambert(vec3 NormSCO, vec3 L)
{
    vec3 colRes = llumAmbient * matamb;
    if (dot(L, NormSCO) > 0)
        colRes = colRes + colFocus * matdiff * dot(L, NormSCO);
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
    float shine = pow(dot(R, V), matshin);
    return colRes + matspec * colFocus * shine;
}

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 NormSCO = normalize(NormalMatrix * normal);
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec4 focusSCO = view * vec4(posFocus, 1.0);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);
    fcolor = Phong(NormSCO, L, vertexSCO);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
