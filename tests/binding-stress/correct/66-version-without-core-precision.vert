#version 330

precision highp float;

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
    vec3 NormSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertexSCO.xyz);
    vec3 colRes = llumAmbient * matamb;
    if (dot(L, NormSCO) > 0.0)
        colRes += colFocus * matdiff * dot(L, NormSCO);
    if (!(dot(NormSCO, L) < 0.0) && !(matshin == 0.0)) {
        vec3 R = reflect(-L, NormSCO);
        vec3 V = normalize(-vertexSCO.xyz);
        if (!(dot(R, V) < 0.0))
            colRes += matspec * colFocus * pow(max(0.0, dot(R, V)), matshin);
    }
    fcolor = colRes;
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
