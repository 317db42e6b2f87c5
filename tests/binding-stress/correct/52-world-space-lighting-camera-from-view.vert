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
uniform vec3 posFocus;    // SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

// Tot en SCA: com que view és una transformació rígida, els angles (i per tant el color)
// són els mateixos que en SCO. L'observador en SCA és inverse(view) * (0,0,0,1).
void main()
{
    vec3 vertexSCA = (TG * vec4(vertex, 1.0)).xyz;
    vec3 normalSCA = normalize(transpose(inverse(mat3(TG))) * normal);
    vec3 obsSCA = (inverse(view) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;

    vec3 L = normalize(posFocus - vertexSCA);
    vec3 V = normalize(obsSCA - vertexSCA);
    float NL = dot(normalSCA, L);

    vec3 colRes = llumAmbient * matamb;
    if (NL > 0.0)
        colRes += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        float RV = dot(reflect(-L, normalSCA), V);
        if (RV >= 0.0)
            colRes += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = colRes;
    gl_Position = proj * view * vec4(vertexSCA, 1.0);
}
