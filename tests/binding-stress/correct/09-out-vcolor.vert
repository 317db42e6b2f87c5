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

out vec3 vColor;   // the fragment shader reads vColor

void main()
{
    vec4 eyePos = view * TG * vec4(vertex, 1.0);
    vec3 eyeNormal = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 toLight = normalize((view * vec4(posFocus, 1.0)).xyz - eyePos.xyz);
    float lambert = dot(eyeNormal, toLight);

    vColor = llumAmbient * matamb;
    if (lambert > 0.0)
        vColor += colFocus * matdiff * lambert;
    if (lambert >= 0.0 && matshin != 0.0) {
        float rv = dot(reflect(-toLight, eyeNormal), normalize(-eyePos.xyz));
        if (rv >= 0.0)
            vColor += colFocus * matspec * pow(rv, matshin);
    }
    gl_Position = proj * eyePos;
}
