// A student who made the window in code: a QMainWindow with the GL widget in the middle and a status bar.
#include <QMainWindow>

class MyGLWidget;

class Finestra : public QMainWindow {
  Q_OBJECT

 public:
  explicit Finestra(QWidget *parent = nullptr);

 private:
  MyGLWidget *glWidget;
};
