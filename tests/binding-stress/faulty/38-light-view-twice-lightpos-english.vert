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
uniform vec3 lightPos;      // world space
uniform vec3 lightColor;
uniform vec3 ambientLight;

out vec3 fcolor;

vec3 toEye(vec3 p) { return (view * vec4(p, 1.0)).xyz; }

vec3 phong(vec3 n, vec3 l, vec3 p)
{
    vec3 result = ambientLight * matamb;
    float nDotL = dot(n, l);
    if (nDotL > 0.0)
        result += lightColor * matdiff * nDotL;
    if (nDotL < 0.0 || matshin == 0.0)
        return result;
    float rDotV = dot(reflect(-l, n), normalize(-p));
    if (rDotV >= 0.0)
        result += lightColor * matspec * pow(rDotV, matshin);
    return result;
}

void main()
{
    vec3 p = (view * TG * vec4(vertex, 1.0)).xyz;
    vec3 n = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 lightEye = toEye(lightPos);
    vec3 l = normalize(toEye(lightEye) - p);     // toEye once more
    fcolor = phong(n, l, p);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
