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

float factorDifus(vec3 N, vec3 L)
{
    return max(0.0, dot(N, L));
}

float factorEspecular(vec3 N, vec3 L, vec3 V, float n)
{
    if (n == 0.0 || dot(N, L) < 0.0)
        return 0.0;
    float rv = dot(reflect(-L, N), V);
    return rv < 0.0 ? 0.0 : pow(rv, n);
}

void main()
{
    vec4 P = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - P.xyz);
    vec3 V = normalize(-P.xyz);
    fcolor = llumAmbient * matamb
           + colFocus * matdiff * factorDifus(N, L)
           + colFocus * matspec * factorEspecular(N, L, V, matshin);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
