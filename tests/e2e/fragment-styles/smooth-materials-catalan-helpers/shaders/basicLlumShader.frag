#version 330 core

in vec3 vertSCO;
in vec3 normSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;
uniform vec3 posFocus;   // en SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec4 FragColor;

vec3 Ambient() { return llumAmbient * fmatamb; }

vec3 Difus(vec3 NormSCO, vec3 L)
{
    if (dot(L, NormSCO) > 0.0) return colFocus * fmatdiff * dot(L, NormSCO);
    return vec3(0.0);
}

vec3 Especular(vec3 NormSCO, vec3 L, vec3 vertexSCO)
{
    if (dot(NormSCO, L) < 0.0 || fmatshin == 0.0) return vec3(0.0);
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertexSCO);
    if (dot(R, V) < 0.0) return vec3(0.0);
    return fmatspec * colFocus * pow(max(0.0, dot(R, V)), fmatshin);
}

void main()
{
    // Les normals interpolades ja no són unitàries: es normalitzen aquí
    vec3 N = normalize(normSCO);
    vec3 focusSCO = (view * vec4(posFocus, 1.0)).xyz;
    vec3 L = normalize(focusSCO - vertSCO);
    FragColor = vec4(Ambient() + Difus(N, L) + Especular(N, L, vertSCO), 1.0);
}
