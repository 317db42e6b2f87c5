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
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    mat4 modelView = view * TG;
    mat3 normalMatrix = inverse(transpose(mat3(modelView)));

    vec4 vertSCO = modelView * vec4(vertex, 1.0);
    vec3 normSCO = normalize(normalMatrix * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertSCO.xyz);

    vec3 ambient = llumAmbient * matamb;
    vec3 diffuse = vec3(0.0);
    vec3 specular = vec3(0.0);
    float cosTheta = dot(normSCO, L);
    if (cosTheta > 0.0) {
        diffuse = colFocus * matdiff * cosTheta;
        if (matshin != 0.0) {
            float cosAlpha = dot(reflect(-L, normSCO), normalize(-vertSCO.xyz));
            if (cosAlpha > 0.0)
                specular = colFocus * matspec * pow(cosAlpha, matshin);
        }
    }
    fcolor = ambient + diffuse + specular;
    gl_Position = proj * modelView * vec4(vertex, 1.0);
}
