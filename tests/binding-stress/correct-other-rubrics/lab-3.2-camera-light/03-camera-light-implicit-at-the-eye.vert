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
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

// The light is at the camera: L and V are the same direction, from the vertex to the origin of SCO.
void main()
{
    vec4 P = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(-P.xyz);
    vec3 V = L;

    vec3 colour = llumAmbient * matamb;
    float NL = dot(N, L);
    if (NL > 0.0)
        colour += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        float RV = dot(reflect(-L, N), V);
        if (RV >= 0.0)
            colour += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = colour;
    gl_Position = proj * P;
}
