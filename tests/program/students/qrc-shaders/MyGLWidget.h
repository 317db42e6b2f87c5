#include <QKeyEvent>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShader>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>

#define GLM_FORCE_RADIANS
#include "glm/glm.hpp"
#include "glm/gtc/matrix_transform.hpp"
#include "model.h"

class MyGLWidget : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  MyGLWidget(QWidget *parent = 0);
  ~MyGLWidget();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int width, int height) override;
  void keyPressEvent(QKeyEvent *event) override;

 private:
  void creaBuffersModel();
  void creaBuffersTerraIParet();
  void carregaShaders();
  void iniEscena();
  void iniCamera();
  void projectTransform();
  void viewTransform();
  void modelTransformModel();
  void modelTransformTerra();
  void enviaFocus();

  GLuint VAO_Model = 0, VAO_Terra = 0;
  GLint transLoc, projLoc, viewLoc;
  GLint posFocusLoc, colFocusLoc, llumAmbientLoc;
  GLint vertexLoc, normalLoc, matambLoc, matdiffLoc, matspecLoc, matshinLoc;
  QOpenGLShaderProgram *program = nullptr;

  Model patr;
  glm::vec3 centrePatr;
  float escala = 1;
  glm::vec3 centreEsc;
  float radiEsc = 1, fov = 1, ra = 1, zn = 1, zf = 10;
  float angleY = 0;

  glm::vec3 posFocus = glm::vec3(1, 0, 1);  // in SCA
  glm::vec3 colFocus = glm::vec3(0.8, 0.8, 0.8);
  glm::vec3 llumAmbient = glm::vec3(0.2, 0.2, 0.2);
};
