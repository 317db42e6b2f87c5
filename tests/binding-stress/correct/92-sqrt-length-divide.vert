#version 330 core

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj, view, TG;
uniform vec3 posFocus, colFocus, llumAmbient;

out vec3 fcolor;

vec3 unit(vec3 v)
{
    float len = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return v / len;
}

void main()
{
    vec4 vSCO = view * TG * vec4(vertex, 1.0);
    mat3 NM = inverse(transpose(mat3(view * TG)));
    vec3 N = unit(NM * normal);
    vec3 L = unit(vec3(view * vec4(posFocus, 1.0)) - vSCO.xyz);
    vec3 V = unit(-vSCO.xyz);

    float cosine = clamp(dot(N, L), 0.0, 1.0);
    vec3 c = llumAmbient * matamb + colFocus * matdiff * cosine;
    if (cosine > 0.0 && matshin != 0.0) {
        vec3 R = 2.0 * dot(N, L) * N - L;
        c = c + matspec * colFocus * pow(max(0.0, dot(R, V)), matshin);
    }
    fcolor = c;
    gl_Position = proj * vSCO;
}
