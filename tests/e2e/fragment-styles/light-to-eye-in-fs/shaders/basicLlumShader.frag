#version 330 core

in vec4 posEye;
in vec3 nEye;
flat in vec3 ka;
flat in vec3 kd;
flat in vec3 ks;
flat in float shininess;

uniform mat4 view;
uniform vec3 lightPos;       // world space
uniform vec3 lightColor;
uniform vec3 ambientLight;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(nEye);
    vec4 lightEye = view * vec4(lightPos, 1.0);
    vec3 l = normalize(lightEye.xyz / lightEye.w - posEye.xyz / posEye.w);
    vec3 v = normalize(-posEye.xyz);
    float lambert = max(dot(n, l), 0.0);
    vec3 colour = ambientLight * ka + lightColor * kd * lambert;
    if (lambert > 0.0 && shininess > 0.0) {
        vec3 r = reflect(-l, n);
        colour += lightColor * ks * pow(max(dot(r, v), 0.0), shininess);
    }
    fragColor = vec4(colour, 1.0);
}
