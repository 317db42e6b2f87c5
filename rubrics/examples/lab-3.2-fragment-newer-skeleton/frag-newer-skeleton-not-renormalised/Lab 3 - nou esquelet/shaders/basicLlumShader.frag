#version 330 core

in vec4 vertSCO;
in vec3 NormSCO;
in vec3 fmatamb;
in vec3 fmatdiff;
in vec3 fmatspec;
in float fmatshin;

uniform mat4 view;

uniform vec3 posFocus;  // en SCA
uniform vec3 colorFocus;
uniform vec3 llumAmbient;

out vec4 FragColor;

vec3 Ambient() {
    return llumAmbient * fmatamb;
}

vec3 Difus (vec3 NormSCO, vec3 L, vec3 colFocus)
{
    // Fixeu-vos que SOLS es retorna el terme difús
    vec3 colRes = vec3(0);
    if (dot (L, NormSCO) > 0)
      colRes = colFocus * fmatdiff * dot (L, NormSCO);
    return (colRes);
}

vec3 Especular (vec3 NormSCO, vec3 L, vec4 vertSCO, vec3 colFocus)
{
    // Fixeu-vos que SOLS es retorna el terme especular!
    vec3 colRes = vec3 (0);
    if ((dot(NormSCO,L) < 0) || (fmatshin == 0))
      return colRes;  // no hi ha component especular

    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz); // perquè la càmera està a (0,0,0) en SCO

    if (dot(R, V) < 0)
      return colRes;  // no hi ha component especular

    float shine = pow(max(0.0, dot(R, V)), fmatshin);
    return (fmatspec * colFocus * shine);
}

void main()
{
    // Els vectors interpolats s'han de tornar a normalitzar
    vec3 N = NormSCO;
    vec3 LSCO = normalize ((view * vec4 (posFocus, 1.0)).xyz - vertSCO.xyz);
    FragColor = vec4 (Ambient() + Difus (N, LSCO, colorFocus) + Especular (N, LSCO, vertSCO, colorFocus), 1.0);
}
