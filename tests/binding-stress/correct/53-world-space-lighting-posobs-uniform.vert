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
uniform vec3 posFocus;   // SCA
uniform vec3 posObs;     // la posició de la càmera (OBS) en SCA, la mateixa que fa servir el lookAt
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

vec3 Lambert(vec3 N, vec3 L)
{
    vec3 colRes = llumAmbient * matamb;
    if (dot(L, N) > 0)
        colRes = colRes + colFocus * matdiff * dot(L, N);
    return colRes;
}

vec3 Phong(vec3 N, vec3 L, vec3 vertSCA)
{
    vec3 colRes = Lambert(N, L);
    if (dot(N, L) < 0)
        return colRes;
    vec3 R = reflect(-L, N);
    vec3 V = normalize(posObs - vertSCA);
    if ((dot(R, V) < 0) || (matshin == 0))
        return colRes;
    return colRes + matspec * colFocus * pow(max(0.0, dot(R, V)), matshin);
}

void main()
{
    vec4 vertSCA = TG * vec4(vertex, 1.0);
    vec3 NormSCA = normalize(inverse(transpose(mat3(TG))) * normal);
    vec3 L = normalize(posFocus - vertSCA.xyz);
    fcolor = Phong(NormSCA, L, vertSCA.xyz);
    gl_Position = proj * view * vertSCA;
}
