#include <QApplication>
#include <QSurfaceFormat>

#include "Finestra.h"

int main(int argc, char **argv) {
  QApplication app(argc, argv);
  QSurfaceFormat f;
  f.setVersion(3, 3);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(f);

  Finestra *window = new Finestra;
  window->show();
  return app.exec();
}
