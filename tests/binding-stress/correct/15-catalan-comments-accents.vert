#version 330 core

// Shader de vèrtexs de la sessió 3.1: il·luminació de Phong calculada per vèrtex, tot en SCO
// (sistema de coordenades d'observador). El focus és d'escena: la posició arriba en SCA.

in vec3 vertex;      // posició del vèrtex, en coordenades de l'objecte
in vec3 normal;      // normal del vèrtex, també de l'objecte

in vec3 matamb;      // component ambient del material (ka)
in vec3 matdiff;     // component difusa (kd)
in vec3 matspec;     // component especular (ks)
in float matshin;    // brillantor: de 0 a 128; amb 0 no hi ha taca especular

uniform mat4 proj;   // matriu de projecció
uniform mat4 view;   // matriu de càmera (SCA -> SCO)
uniform mat4 TG;     // transformació geomètrica del model

uniform vec3 posFocus;     // posició del focus, en SCA: cal passar-la a SCO amb la view
uniform vec3 colFocus;     // color (intensitat) del focus
uniform vec3 llumAmbient;  // llum ambient de l'escena

out vec3 fcolor;     // color calculat, que s'interpolarà per als fragments

// Lambert: ambient + difusa. Els vectors que rep han d'estar normalitzats!
vec3 Lambert (vec3 NormSCO, vec3 L)
{
    vec3 colRes = llumAmbient * matamb;          // sempre hi ha la part ambient
    if (dot (L, NormSCO) > 0)                    // la llum arriba per davant de la cara
      colRes = colRes + colFocus * matdiff * dot (L, NormSCO);
    return (colRes);
}

// Phong: Lambert + la taca especular, que depèn d'on és l'observador (0,0,0 en SCO).
vec3 Phong (vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert (NormSCO, L);
    if (dot (NormSCO, L) < 0)                     // la llum ve del darrere: no hi ha reflex
      return colRes;
    vec3 R = reflect (-L, NormSCO);               // la direcció del raig reflectit
    vec3 V = normalize (-vertSCO.xyz);            // del vèrtex cap a l'observador
    if ((dot (R, V) < 0) || (matshin == 0))       // reflex d'esquena, o material mat
      return colRes;
    float shine = pow (max (0.0, dot (R, V)), matshin);
    return (colRes + matspec * colFocus * shine);
}

void main()
{
    // La NormalMatrix: inversa de la transposada de view*TG (el primer mètode de l'enunciat)
    mat3 NormalMatrix = inverse (transpose (mat3 (view * TG)));
    vec3 NormSCO = normalize (NormalMatrix * normal);       // normal en SCO, normalitzada
    vec4 vertexSCO = view * TG * vec4 (vertex, 1.0);        // vèrtex en SCO
    vec4 focusSCO = view * vec4 (posFocus, 1.0);            // el focus és d'escena: SCA -> SCO
    vec3 L = normalize (focusSCO.xyz - vertexSCO.xyz);      // del vèrtex cap al focus

    fcolor = Phong (NormSCO, L, vertexSCO);
    gl_Position = proj * view * TG * vec4 (vertex, 1.0);   // projecció · càmera · model
}
