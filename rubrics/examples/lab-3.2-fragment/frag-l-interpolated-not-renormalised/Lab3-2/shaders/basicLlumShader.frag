#version 330 core

in vec4 vertexSCO;
in vec3 Lv;
in vec3 normalSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;     // world space (SCA)
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec4 FragColor;

vec3 Lambert(vec3 NormSCO, vec3 L)
{
    vec3 colRes = llumAmbient * fmatamb;
    if (dot(L, NormSCO) > 0)
        colRes = colRes + colFocus * fmatdiff * dot(L, NormSCO);
    return colRes;
}

vec3 Phong(vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert(NormSCO, L);
    if (dot(NormSCO, L) < 0)
        return colRes;
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    if ((dot(R, V) < 0) || (fmatshin == 0))
        return colRes;
    float shine = pow(dot(R, V), fmatshin);
    return colRes + fmatspec * colFocus * shine;
}

void main()
{
    vec3 NormSCO = normalize(normalSCO);
    vec3 L = Lv;
    FragColor = vec4(Phong(NormSCO, L, vertexSCO), 1.0);
}
