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

#define SATURA(x) max((x), 0.0)

void main()
{
    vec4 v = vec4(vertex, 1.0);
    v = TG * v;         // SCM -> SCA
    v = view * v;       // SCA -> SCO
    vec4 posSCO = v;
    v = proj * v;       // SCO -> clipping
    gl_Position = v;

    mat3 NM = mat3(view * TG);
    NM = transpose(NM);
    NM = inverse(NM);
    vec3 N = normalize(NM * normal);

    vec4 f = vec4(posFocus, 1.0);
    f = view * f;
    vec3 L = normalize(f.xyz - posSCO.xyz);

    vec3 c = llumAmbient * matamb + colFocus * matdiff * SATURA(dot(N, L));
    if (dot(N, L) >= 0.0 && matshin != 0.0)
        c += colFocus * matspec * pow(SATURA(dot(reflect(-L, N), normalize(-posSCO.xyz))), matshin);
    fcolor = c;
}
