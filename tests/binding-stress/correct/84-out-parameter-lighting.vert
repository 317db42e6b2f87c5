# version 330 core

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

void termes(vec3 N, vec3 L, vec3 V, out vec3 amb, out vec3 dif, out vec3 esp)
{
    amb = llumAmbient * matamb;
    dif = vec3(0.0);
    esp = vec3(0.0);
    float NL = dot(N, L);
    if (NL <= 0.0) return;
    dif = colFocus * matdiff * NL;
    float RV = dot(reflect(-L, N), V);
    if (RV > 0.0 && matshin != 0.0)
        esp = colFocus * matspec * pow(RV, matshin);
}

void main()
{
    vec4 P = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - P.xyz);
    vec3 a, d, s;
    termes(N, L, normalize(-P.xyz), a, d, s);
    fcolor = a + d + s;
    gl_Position = proj * P;
}
