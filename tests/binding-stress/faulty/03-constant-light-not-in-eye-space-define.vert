#version 330 core

#define POS_FOCUS vec3(3.0, 6.0, 6.0)   // en SCA

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(POS_FOCUS - vertexSCO.xyz);
    vec3 c = llumAmbient * matamb;
    float NL = dot(N, L);
    if (NL > 0.0) c += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        float RV = dot(reflect(-L, N), normalize(-vertexSCO.xyz));
        if (RV >= 0.0) c += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = c;
    gl_Position = proj * vertexSCO;
}
