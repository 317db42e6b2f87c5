#version 330 core

in vec3 vertex, N;
in vec3 matamb, matdiff, matspec;
in float matshin;

uniform mat4 proj, view, TG;
uniform vec3 posFocus, Ia, If;

out vec3 fcolor;

vec3 color_vertex(vec3 NormSCO, vec3 LSCO, vec4 vertexSCO)
{
    vec3 c = Ia * matspec;
    float NL = dot(NormSCO, LSCO);
    if (NL > 0.0)
        c += If * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        vec3 R = reflect(-LSCO, NormSCO);
        vec3 v = normalize(-vertexSCO.xyz);
        float RV = dot(R, v);
        if (RV >= 0.0)
            c += If * matspec * pow(RV, matshin);
    }
    return c;
}

void main()
{
    mat3 NormalMatrix = inverse (transpose (mat3 (view*TG)));
    vec3 NormSCO = normalize(NormalMatrix*N);
    vec4 vertexSCO = view*TG* vec4(vertex,1.0);
    vec4 focusSCO = view* vec4 (posFocus, 1.0);
    vec3 LSCO = normalize (focusSCO.xyz-vertexSCO.xyz);
    fcolor = color_vertex(NormSCO, LSCO, vertexSCO);
    gl_Position = proj * view * TG * vec4 (vertex, 1.0);
}
