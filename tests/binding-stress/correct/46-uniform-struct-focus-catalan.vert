#version 330 core

struct Focus {
    vec3 posicio;   // en SCA
    vec3 color;
    vec3 ambient;
};

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform Focus focus;

out vec3 fcolor;

vec3 Lambert(vec3 NormSCO, vec3 L)
{
    vec3 colRes = focus.ambient * matamb;
    if (dot(L, NormSCO) > 0)
        colRes = colRes + focus.color * matdiff * dot(L, NormSCO);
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
    return colRes + matspec * focus.color * pow(max(0.0, dot(R, V)), matshin);
}

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 NormSCO = normalize(NormalMatrix * normal);
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec4 focusSCO = view * vec4(focus.posicio, 1.0);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);
    fcolor = Phong(NormSCO, L, vertexSCO);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
