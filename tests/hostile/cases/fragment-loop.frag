#version 330 core

in vec3 fcolor;
out vec4 FragColor;

void main() {
    float acc = 0.0;
    for (int i = 0; i < 1000000000; ++i) acc += sin(float(i) + gl_FragCoord.x);
    FragColor = vec4(fcolor + vec3(acc * 1e-30), 1);
}
