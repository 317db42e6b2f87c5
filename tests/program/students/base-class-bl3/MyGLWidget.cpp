#include "MyGLWidget.h"

void MyGLWidget::initializeGL() {
  BL3GLWidget::initializeGL();
  posFocusLoc = glGetUniformLocation(program->programId(), "posFocus");
  colFocusLoc = glGetUniformLocation(program->programId(), "colFocus");
  llumAmbientLoc = glGetUniformLocation(program->programId(), "llumAmbient");
  enviaFocus();
}

void MyGLWidget::enviaFocus() {
  glUniform3fv(posFocusLoc, 1, &posFocus[0]);
  glUniform3fv(colFocusLoc, 1, &colFocus[0]);
  glUniform3fv(llumAmbientLoc, 1, &llumAmbient[0]);
}

// Plàstic blau: difús blau, especular blanc.
void MyGLWidget::iniMaterialTerra() {
  matAmbTerra = glm::vec3(0.0, 0.0, 0.2);
  matDiffTerra = glm::vec3(0.0, 0.0, 0.8);
  matSpecTerra = glm::vec3(1.0, 1.0, 1.0);
  matShinTerra = 100;
}

void MyGLWidget::keyPressEvent(QKeyEvent *event) {
  makeCurrent();
  switch (event->key()) {
    case Qt::Key_K:
      posFocus.x -= 0.5;
      enviaFocus();
      update();
      break;
    case Qt::Key_L:
      posFocus.x += 0.5;
      enviaFocus();
      update();
      break;
    default:
      BL3GLWidget::keyPressEvent(event);
      break;
  }
}
