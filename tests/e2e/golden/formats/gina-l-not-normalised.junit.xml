<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="shader-grader" tests="5" failures="2" errors="0" time="0">
  <testsuite name="submissions-sample/gina-l-not-normalised" tests="5" failures="2" errors="0" skipped="0" time="0" file="submissions-sample/gina-l-not-normalised/Lab3-Illuminacio/shaders/basicLlumShader.vert">
    <properties>
      <property name="verdict" value="failed"/>
      <property name="summary" value="2 of 5 criteria failed"/>
      <property name="score" value="4"/>
      <property name="max-score" value="10"/>
      <property name="rubric" value="lab-3.1-phong"/>
      <property name="shader" value="Lab3-Illuminacio/shaders/basicLlumShader.vert"/>
    </properties>
    <testcase classname="shader-grader.lab-3.1-phong" name="compiles: Compiles and links" time="0"/>
    <testcase classname="shader-grader.lab-3.1-phong" name="position: gl_Position = proj * view * TG * vertex" time="0"/>
    <testcase classname="shader-grader.lab-3.1-phong" name="ambient-diffuse: Ambient and diffuse terms (Lambert)" time="0">
      <failure message="the colour matches the reference in 0 of 6 scenarios; worst: lambert-light-moved (no specular, light moved to (-4, 5, 4)), where your colour is NaN or infinite at 121 of 1516 vertices (a division by zero, normalize() of a zero vector, pow() of a negative number, or a value so large it overflows)" type="failed">the colour matches the reference in 0 of 6 scenarios; worst: lambert-light-moved (no specular, light moved to (-4, 5, 4)), where your colour is NaN or infinite at 121 of 1516 vertices (a division by zero, normalize() of a zero vector, pow() of a negative number, or a value so large it overflows)

terms: ambient right, diffuse wrong, specular wrong

diagnosis:
  L is not normalised [l-not-normalised]
      dot(N, L) is the cosine only for unit vectors: an unnormalised L makes the diffuse term grow with the distance to the light, and the specular term explode.
      fix: vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);
      at Lab3-Illuminacio/shaders/basicLlumShader.vert:63
        63 |     vec3 L = focusSCO.xyz - vertexSCO.xyz;

at submissions-sample/gina-l-not-normalised/Lab3-Illuminacio/shaders/basicLlumShader.vert:63
</failure>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="specular: Specular term (Phong)" time="0">
      <failure message="the colour matches the reference in 0 of 24 scenarios; worst: shininess-128 (every material has shininess 128), where your colour is NaN or infinite at 202 of 1516 vertices (a division by zero, normalize() of a zero vector, pow() of a negative number, or a value so large it overflows)" type="failed">the colour matches the reference in 0 of 24 scenarios; worst: shininess-128 (every material has shininess 128), where your colour is NaN or infinite at 202 of 1516 vertices (a division by zero, normalize() of a zero vector, pow() of a negative number, or a value so large it overflows)

terms: ambient right, diffuse wrong, specular wrong

diagnosis:
  L is not normalised [l-not-normalised]
      dot(N, L) is the cosine only for unit vectors: an unnormalised L makes the diffuse term grow with the distance to the light, and the specular term explode.
      fix: vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);
      at Lab3-Illuminacio/shaders/basicLlumShader.vert:63
        63 |     vec3 L = focusSCO.xyz - vertexSCO.xyz;

at submissions-sample/gina-l-not-normalised/Lab3-Illuminacio/shaders/basicLlumShader.vert:63
</failure>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="scene-light: The light belongs to the scene: moving the camera does not change the diffuse shading" time="0"/>
  </testsuite>
</testsuites>
