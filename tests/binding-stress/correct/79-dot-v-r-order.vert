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

vec3 Lambert(vec3 N, vec3 L)
{
    vec3 colRes = llumAmbient * matamb;
    if (dot(N, L) > 0)
        colRes += colFocus * matdiff * dot(N, L);
    return colRes;
}

vec3 Phong(vec3 N, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert(N, L);
    if (dot(N, L) < 0)
        return colRes;
    vec3 V = normalize(vec3(0.0) - vertSCO.xyz);
    vec3 R = reflect(-L, N);
    float cosAlpha = dot(V, R);
    if (cosAlpha < 0 || matshin == 0)
        return colRes;
    return colRes + colFocus * matspec * pow(cosAlpha, matshin);
}

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 N = normalize(NormalMatrix * normal);
    vec4 vertSCO = view * TG * vec4(vertex, 1.0);
    vec3 L = normalize(vec3(view * vec4(posFocus, 1.0)) - vec3(vertSCO));
    fcolor = Phong(N, L, vertSCO);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
