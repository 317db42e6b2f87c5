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
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void afegeixFocus(inout vec3 color, vec3 N, vec3 vertSCO, vec3 focusSCO, vec3 colorFocus)
{
    vec3 L = normalize(focusSCO - vertSCO);
    float NL = dot(N, L);
    if (NL < 0.0)
        return;
    color += colorFocus * matdiff * NL;
    if (matshin == 0.0)
        return;
    float RV = dot(reflect(-L, N), normalize(-vertSCO));
    if (RV >= 0.0)
        color += colorFocus * matspec * pow(RV, matshin);
}

void main()
{
    vec3 vertSCO = (view * TG * vec4(vertex, 1.0)).xyz;
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 color = llumAmbient * matamb;
    afegeixFocus(color, N, vertSCO, (view * vec4(posFocus, 1.0)).xyz, colFocus);
    fcolor = color;
    gl_Position = proj * vec4(vertSCO, 1.0);
}
