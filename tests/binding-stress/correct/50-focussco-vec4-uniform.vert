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
uniform vec4 focusSCO;     // ja en SCO: View * (posFocus, 1) calculat al MyGLWidget
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 NormSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);
    float cosFi = dot(NormSCO, L);

    vec3 colRes = llumAmbient * matamb;
    if (cosFi > 0.0)
        colRes += colFocus * matdiff * cosFi;
    if (cosFi >= 0.0 && matshin != 0.0) {
        float cosAlfa = dot(reflect(-L, NormSCO), normalize(-vertexSCO.xyz));
        if (cosAlfa >= 0.0)
            colRes += colFocus * matspec * pow(cosAlfa, matshin);
    }
    fcolor = colRes;
    gl_Position = proj * vertexSCO;
}
