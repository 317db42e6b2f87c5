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

void main()
{
    mat3 NM = inverse(transpose(mat3(view * TG)));
    vec3 N = normalize(NM * normal);
    vec4 vSCO = view * TG * vec4(vertex, 1.0);
    vec4 fSCO = view * vec4(posFocus, 1.0);
    vec3 L = normalize(fSCO.xyz - vSCO.xyz);
    vec3 V = normalize(-vSCO.xyz);
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    fcolor = llumAmbient * matamb;
    if (NdotL > 0.0) {
        fcolor += colFocus * matdiff * NdotL;
        float RdotV = max(dot(R, V), 0.0);
        if (matshin > 0.0)
            fcolor += 2.0 * matspec * colFocus * pow(RdotV, matshin);
    }
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
