#version 330 core
#define B0 vertex.x
#define B1 B0 + B0
#define B2 B1 + B1
#define B3 B2 + B2
#define B4 B3 + B3
#define B5 B4 + B4
#define B6 B5 + B5
#define B7 B6 + B6
#define B8 B7 + B7
#define B9 B8 + B8
#define B10 B9 + B9
#define B11 B10 + B10
#define B12 B11 + B11
#define B13 B12 + B12
#define B14 B13 + B13
#define B15 B14 + B14
#define B16 B15 + B15
#define B17 B16 + B16
#define B18 B17 + B17
#define B19 B18 + B18
#define B20 B19 + B19
#define B21 B20 + B20
#define B22 B21 + B21
#define B23 B22 + B22
#define B24 B23 + B23
#define B25 B24 + B24
#define B26 B25 + B25
#define B27 B26 + B26
#define B28 B27 + B27
#define B29 B28 + B28
#define B30 B29 + B29
#define B31 B30 + B30
#define B32 B31 + B31
#define B33 B32 + B32
#define B34 B33 + B33
#define B35 B34 + B34
#define B36 B35 + B35
#define B37 B36 + B36
#define B38 B37 + B37
#define B39 B38 + B38
#define B40 B39 + B39

in vec3 vertex;
in vec3 normal;

in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

// Valors per als components que necessitem del focus de llum
uniform vec3 posFocus;  // en SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

vec3 Lambert (vec3 NormSCO, vec3 L)
{
    // S'assumeix que els vectors que es reben com a paràmetres estan normalitzats

    // Inicialitzem color a component ambient
    vec3 colRes = llumAmbient * matamb;

    // Afegim component difusa, si n'hi ha
    if (dot (L, NormSCO) > 0)
      colRes = colRes + colFocus * matdiff * dot (L, NormSCO);
    return (colRes);
}

vec3 Phong (vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    // Els vectors estan normalitzats

    // Inicialitzem color a Lambert
    vec3 colRes = Lambert (NormSCO, L);

    // Calculem R i V
    if (dot(NormSCO,L) < 0)
      return colRes;  // no hi ha component especular

    vec3 R = reflect(-L, NormSCO); // equival a: 2.0*dot(NormSCO,L)*NormSCO - L;
    vec3 V = normalize(-vertSCO.xyz); // perquè la càmera està a (0,0,0) en SCO

    if ((dot(R, V) < 0) || (matshin == 0))
      return colRes;  // no hi ha component especular

    // Afegim la component especular
    float shine = pow(max(0.0, dot(R, V)), matshin);
    return (colRes + matspec * colFocus * shine);
}

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 NormSCO = normalize(NormalMatrix * normal);
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec4 focusSCO = view * vec4(posFocus, 1.0);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);

    fcolor = Phong(NormSCO, L, vertexSCO);
    gl_Position = proj * view * TG * vec4 (vertex, 1.0 + 0.0 * (B40));
}
