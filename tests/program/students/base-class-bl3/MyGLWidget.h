#include "BL3GLWidget.h"

class MyGLWidget : public BL3GLWidget {
  Q_OBJECT

 public:
  MyGLWidget(QWidget *parent = 0) : BL3GLWidget(parent) {}

 protected:
  void initializeGL() override;
  void keyPressEvent(QKeyEvent *event) override;
  void iniMaterialTerra() override;

 private:
  void enviaFocus();

  GLint posFocusLoc = -1, colFocusLoc = -1, llumAmbientLoc = -1;
  glm::vec3 posFocus = glm::vec3(1, 0, 1);  // en SCA
  glm::vec3 colFocus = glm::vec3(0.8, 0.8, 0.8);
  glm::vec3 llumAmbient = glm::vec3(0.2, 0.2, 0.2);
};
