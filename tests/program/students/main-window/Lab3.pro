TEMPLATE = app
TARGET = Finestra
QT += opengl widgets
CONFIG += c++14

INCLUDEPATH += ./Model
HEADERS = Finestra.h MyGLWidget.h ./Model/model.h
SOURCES = $$PWD/main.cpp Finestra.cpp MyGLWidget.cpp ./Model/model.cpp
