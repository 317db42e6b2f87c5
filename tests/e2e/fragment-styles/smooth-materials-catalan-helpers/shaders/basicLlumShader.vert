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

// Tot passa al fragment shader (sense flat: el material és el mateix a tots els vèrtexs d'un objecte)
out vec3 vertSCO;
out vec3 normSCO;
out vec3 fmatamb;
out vec3 fmatdiff;
out vec3 fmatspec;
out float fmatshin;

void main()
{
    vertSCO = (view * TG * vec4(vertex, 1.0)).xyz;
    normSCO = inverse(transpose(mat3(view * TG))) * normal;
    fmatamb = matamb;
    fmatdiff = matdiff;
    fmatspec = matspec;
    fmatshin = matshin;
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
