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
uniform mat4 matriuNormals;  // glm::transpose(glm::inverse(TG)) des del MyGLWidget
uniform vec3 posCamera;      // l'observador en SCA (OBS del MyGLWidget)
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

vec3 phong(vec3 N, vec3 L, vec3 V)
{
    vec3 c = llumAmbient * matamb;
    float d = max(dot(N, L), 0.0);
    c += colFocus * matdiff * d;
    if (d > 0.0 && matshin != 0.0)
        c += colFocus * matspec * pow(max(dot(reflect(-L, N), V), 0.0), matshin);
    return c;
}

void main()
{
    vec3 p = (TG * vec4(vertex, 1.0)).xyz;
    vec3 N = normalize((matriuNormals * vec4(normal, 0.0)).xyz);
    fcolor = phong(N, normalize(posFocus - p), normalize(posCamera - p));
    gl_Position = proj * view * vec4(p, 1.0);
}
