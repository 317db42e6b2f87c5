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
uniform mat3 NormalMatrix;   // glm::inverseTranspose(glm::mat3(View*TG)) des del MyGLWidget
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    // la normal "encara" s'ha de passar a SCO: però la NormalMatrix ja hi porta la view
    vec3 NormSCO = normalize(mat3(view) * NormalMatrix * normal);
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertexSCO.xyz);

    vec3 c = llumAmbient * matamb;
    float NL = dot(NormSCO, L);
    if (NL > 0.0) c += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        float RV = dot(reflect(-L, NormSCO), normalize(-vertexSCO.xyz));
        if (RV >= 0.0) c += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = c;
    gl_Position = proj * vertexSCO;
}
