#version 330 core

in vec3 vertex, N;

in vec3 matamb, matdiff, matspec;

in float matshin;

uniform mat4 proj, view, TG;

uniform vec3 posFocus, Ia, If;

out vec3 fcolor;

vec3 Lambert (vec3 NormSCO, vec3 L)
{
    vec3 colRes = vec3(0.0);
    if (dot (L, NormSCO) > 0)
        colRes = colRes + If * matdiff * dot (L, NormSCO);
    return (colRes);
}

vec3 Phong (vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert (NormSCO, L);
    if (dot (NormSCO, L) < 0)
        return colRes;
    vec3 R = reflect (-L, NormSCO);
    vec3 V = normalize (-vertSCO.xyz);
    if ((dot (R, V) < 0) || (matshin == 0))
        return colRes;
    float shine = pow (dot (R, V), matshin);
    return colRes + matspec * If * shine;
}

void main()
{
    mat3 NormalMatrix= inverse (transpose (mat3 (view*TG)));
    vec3 NormSCO= normalize(NormalMatrix*N);
    vec4 vertexSCO= view*TG* vec4(vertex,1.0);
    vec4 focusSCO = view* vec4 (posFocus, 1.0);
    vec3 LSCO= focusSCO.xyz-vertexSCO.xyz;
    fcolor= Phong(NormSCO, LSCO, vertexSCO);
    gl_Position = proj * view * TG * vec4 (vertex, 1.0);
}
