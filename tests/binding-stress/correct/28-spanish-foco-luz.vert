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

uniform vec3 posFoco;       // posición del foco en SCA
uniform vec3 colFoco;
uniform vec3 luzAmbiente;

out vec3 fcolor;

vec3 Lambert (vec3 NormSCO, vec3 L)
{
    // Los vectores que llegan ya están normalizados
    vec3 colRes = luzAmbiente * matamb;
    if (dot (L, NormSCO) > 0)
        colRes = colRes + colFoco * matdiff * dot (L, NormSCO);
    return (colRes);
}

vec3 Phong (vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert (NormSCO, L);
    if (dot (NormSCO, L) < 0)
        return colRes;  // no hay componente especular
    vec3 R = reflect (-L, NormSCO);
    vec3 V = normalize (-vertSCO.xyz);
    if ((dot (R, V) < 0) || (matshin == 0))
        return colRes;
    float brillo = pow (max (0.0, dot (R, V)), matshin);
    return (colRes + matspec * colFoco * brillo);
}

void main()
{
    mat3 NormalMatrix = inverse (transpose (mat3 (view * TG)));
    vec3 NormSCO = normalize (NormalMatrix * normal);
    vec4 vertSCO = view * TG * vec4 (vertex, 1.0);
    vec4 focoSCO = view * vec4 (posFoco, 1.0);
    vec3 L = normalize (focoSCO.xyz - vertSCO.xyz);
    fcolor = Phong (NormSCO, L, vertSCO);
    gl_Position = proj * view * TG * vec4 (vertex, 1.0);
}
