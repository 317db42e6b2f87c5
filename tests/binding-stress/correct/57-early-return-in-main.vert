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

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    gl_Position = proj * vertexSCO;

    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertexSCO.xyz);

    fcolor = llumAmbient * matamb;
    float NL = dot(N, L);
    if (NL < 0.0)
        return;                       // la llum no arriba: només ambient
    fcolor += colFocus * matdiff * NL;
    if (matshin == 0.0)
        return;                       // material mat
    float RV = dot(reflect(-L, N), normalize(-vertexSCO.xyz));
    if (RV < 0.0)
        return;
    fcolor += colFocus * matspec * pow(RV, matshin);
}
