#version 330 core
// The harness's fragment shader for vertex-lit submissions: shows the interpolated vertex colour.
// The grader renames `fcolor` (and its type) to the submission's own output when they differ.

in vec3 fcolor;
out vec4 FragColor;

void main()
{
    FragColor = vec4(fcolor, 1.0);
}
