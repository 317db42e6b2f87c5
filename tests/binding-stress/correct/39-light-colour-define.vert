#version 330 core

#define COL_FOCUS vec3(0.8)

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
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 N = normalize(NormalMatrix * normal);
    vec4 vSCO = view * TG * vec4(vertex, 1.0);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vSCO.xyz);

    vec3 c = llumAmbient * matamb;
    if (dot(N, L) > 0.0)
        c += COL_FOCUS * matdiff * dot(N, L);
    if (dot(N, L) >= 0.0 && matshin != 0.0) {
        vec3 R = reflect(-L, N);
        float rv = dot(R, normalize(-vSCO.xyz));
        if (rv >= 0.0)
            c += COL_FOCUS * matspec * pow(rv, matshin);
    }
    fcolor = c;
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
