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

vec3 Lambert(vec3 NormSCO, vec3 L)
{
    return llumAmbient * matamb + colFocus * matdiff * max(dot(L, NormSCO), 0.0);
}

vec3 Phong(vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert(NormSCO, L);
    if (matshin > 0.0 && dot(NormSCO, L) > 0.0) {
        vec3 R = reflect(-L, NormSCO);
        vec3 V = normalize(-vertSCO.xyz);
        colRes += matspec * colFocus * pow(max(dot(R, V), 0.0), matshin);
    }
    return colRes;
}

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 NormSCO = normalize(NormalMatrix * normal);
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertexSCO.xyz);
    fcolor = Phong(NormSCO, L, vertexSCO);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
