TEMPLATE = app
QT += opengl widgets
CONFIG += c++14

INCLUDEPATH += ./Model
HEADERS += MyGLWidget.h ./Model/model.h
SOURCES += main.cpp MyGLWidget.cpp ./Model/model.cpp
RESOURCES += shaders.qrc
