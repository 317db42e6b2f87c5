#version 330 core

// Lambert (exercici 1) o Phong (exercici 2)
#define PHONG 1
#define USA_NORMAL_MATRIX_UNIFORM 0

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
#if USA_NORMAL_MATRIX_UNIFORM
uniform mat3 normalMatrix;
#endif

uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 vSCO = view * TG * vec4(vertex, 1.0);
#if USA_NORMAL_MATRIX_UNIFORM
    vec3 N = normalize(normalMatrix * normal);
#else
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
#endif
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vSCO.xyz);
    vec3 color = llumAmbient * matamb;
    float NL = dot(N, L);
    if (NL > 0.0) color += colFocus * matdiff * NL;
#ifdef PHONG
#if PHONG
    vec3 R = reflect(-L, N);
    float RV = dot(R, normalize(-vSCO.xyz));
    if (NL > 0.0 && RV > 0.0 && matshin != 0.0) color += colFocus * matspec * pow(RV, matshin);
#endif
#endif
    fcolor = color;
    gl_Position = proj * vSCO;
}
