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
    mat4 NormalMatrix = inverse(transpose(view * TG));
    vec3 NormSCO = normalize((NormalMatrix * vec4(normal, 0.0)).xyz);   // w = 0: una direcció
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec4 focusSCO = view * vec4(posFocus, 1.0);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);

    vec3 colRes = llumAmbient * matamb;
    float NL = dot(NormSCO, L);
    if (NL > 0.0) colRes += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        vec3 R = reflect(-L, NormSCO);
        float RV = dot(R, normalize(-vertexSCO.xyz));
        if (RV >= 0.0) colRes += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = colRes;
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
