#version 330 core

#define SAT(x) max((x), 0.0)
#define TO_EYE(p) (view * TG * vec4((p), 1.0))
#define DIFFUSE(n, l) (colFocus * matdiff * SAT(dot((n), (l))))
#define SPECULAR(r, v) (colFocus * matspec * pow(SAT(dot((r), (v))), matshin))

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
    vec4 p = TO_EYE(vertex);
    vec3 n = normalize(transpose(inverse(mat3(view * TG))) * normal);
    vec3 l = vec3(view * vec4(posFocus, 1.0)) - p.xyz;  // no normalitzat
    vec3 c = llumAmbient * matamb + DIFFUSE(n, l);
    if (dot(n, l) > 0.0 && matshin > 0.0)
        c += SPECULAR(reflect(-l, n), normalize(-p.xyz));
    fcolor = c;
    gl_Position = proj * p;
}
