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
    mat4 MV = view;
    MV *= TG;
    vec4 vSCO = MV * vec4(vertex, 1.0);
    vec3 N = normalize(transpose(inverse(mat3(MV))) * normal);

    vec3 L = (view * vec4(posFocus, 1.0)).xyz;
    L -= vSCO.xyz;
    L /= length(L);

    vec3 colour = llumAmbient * matamb;
    float d = min(dot(N, L), 1.0);
    if (d > 0.0) {
        colour += colFocus * matdiff * d;
        vec3 R = reflect(-L, N);
        vec3 V = -vSCO.xyz;
        V *= inversesqrt(dot(V, V));
        float s = max(dot(R, V), 0.0);
        if (matshin > 0.0)
            colour += matspec * colFocus * pow(s, matshin);
    }
    fcolor = colour;
    gl_Position = proj * vSCO;
}
