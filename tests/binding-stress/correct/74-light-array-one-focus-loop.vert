#version 330 core

#define NUM_FOCUS 1

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform vec3 posFocus[NUM_FOCUS];   // preparat per a més d'un focus: el sumatori de l'equació
uniform vec3 colFocus[NUM_FOCUS];
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 V = normalize(-vertexSCO.xyz);

    vec3 c = llumAmbient * matamb;
    for (int i = 0; i < NUM_FOCUS; ++i) {
        vec3 L = normalize((view * vec4(posFocus[i], 1.0)).xyz - vertexSCO.xyz);
        float NL = dot(N, L);
        if (NL > 0.0)
            c += colFocus[i] * matdiff * NL;
        if (NL >= 0.0 && matshin != 0.0) {
            float RV = dot(reflect(-L, N), V);
            if (RV >= 0.0)
                c += colFocus[i] * matspec * pow(RV, matshin);
        }
    }
    fcolor = c;
    gl_Position = proj * vertexSCO;
}
