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

// Everything it needs comes in as parameters: no globals inside.
vec3 phongModel(vec3 N, vec3 L, vec3 V, vec3 Ia, vec3 If,
                vec3 ka, vec3 kd, vec3 ks, float n)
{
    vec3 colour = Ia * ka;
    float NL = dot(N, L);
    if (NL <= 0.0)
        return colour;
    colour += If * kd * NL;
    if (n == 0.0)
        return colour;
    float RV = dot(reflect(-L, N), V);
    if (RV > 0.0)
        colour += If * ks * pow(RV, n);
    return colour;
}

void main()
{
    mat4 MV = view * TG;
    vec4 P = MV * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(MV))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - P.xyz);
    vec3 V = normalize(-P.xyz);
    fcolor = phongModel(N, L, V, llumAmbient, colFocus, matamb, matdiff, matspec, matshin);
    gl_Position = proj * P;
}
