<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="shader-grader" tests="5" failures="0" errors="0" time="0">
  <testsuite name="submissions-sample/alba-phong-skeleton" tests="5" failures="0" errors="0" skipped="0" time="0" file="submissions-sample/alba-phong-skeleton/Lab3-Illuminacio/shaders/basicLlumShader.vert">
    <properties>
      <property name="verdict" value="passed"/>
      <property name="summary" value="every criterion passed"/>
      <property name="score" value="10"/>
      <property name="max-score" value="10"/>
      <property name="rubric" value="lab-3.1-phong"/>
      <property name="shader" value="Lab3-Illuminacio/shaders/basicLlumShader.vert"/>
    </properties>
    <testcase classname="shader-grader.lab-3.1-phong" name="compiles: Compiles and links" time="0"/>
    <testcase classname="shader-grader.lab-3.1-phong" name="position: gl_Position = proj * view * TG * vertex" time="0"/>
    <testcase classname="shader-grader.lab-3.1-phong" name="ambient-diffuse: Ambient and diffuse terms (Lambert)" time="0"/>
    <testcase classname="shader-grader.lab-3.1-phong" name="specular: Specular term (Phong)" time="0"/>
    <testcase classname="shader-grader.lab-3.1-phong" name="scene-light: The light belongs to the scene: moving the camera does not change the diffuse shading" time="0"/>
  </testsuite>
</testsuites>
