// The grader's harness, compiled into the student's program beside their own sources (Qt 5 only, no grader
// code). The student's main() runs as they wrote it: whatever window it shows (MyForm, a QMainWindow, the GL
// widget itself) is what the harness drives. A startup function (run inside the QApplication constructor)
// asks for a GL 3.3 core context with a depth buffer (the course's format; the student's main may set its
// own after), and watches, through an event filter on the application, for the first window shown that holds
// a QOpenGLWidget. It makes that window 512 x 512, waits for the GL widget's first frame, then follows the
// script in $GRADER_HARNESS_SCRIPT, one step per ';':
//   grab:NAME     the GL widget's framebuffer to $GRADER_HARNESS_OUT/NAME.png
//   key:NAME      a key press and release (a letter, or Left, Right, Up, Down, PageUp, PageDown, Plus, Minus)
//                 sent to the GL widget, then a wait for the repaint it asks for
// Each step is told to the GL spy (grader_spy_mark, when the spy is loaded) and written to
// $GRADER_HARNESS_OUT/events.jsonl, flushed line by line, so a run cut short says how far it got.
// Exit codes: 0 the script ran to its end; 3 no window with a QOpenGLWidget was shown in time; 4 no first
// frame in time.

#include <QApplication>
#include <QCoreApplication>
#include <QEvent>
#include <QImage>
#include <QKeyEvent>
#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWidget>

#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <string>
#include <vector>

namespace {

using SpyMark = void (*)(const char*);

constexpr int kNoWindowMs = 15000;    // from the QApplication to a window with a GL widget
constexpr int kFirstFrameMs = 15000;  // from that window shown to the GL widget's first frame
constexpr int kRepaintMs = 2000;      // from a key to the repaint the program asks for
constexpr int kForcedRepaintMs = 3000;

std::string jsonText(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::vector<std::string> splitSteps(const char* script) {
  std::vector<std::string> steps;
  std::string current;
  for (const char* c = script != nullptr ? script : ""; *c != '\0'; ++c) {
    if (*c == ';') {
      if (!current.empty()) steps.push_back(current);
      current.clear();
    } else {
      current += *c;
    }
  }
  if (!current.empty()) steps.push_back(current);
  return steps;
}

class Harness : public QObject {
 public:
  Harness() {
    const char* outEnv = std::getenv("GRADER_HARNESS_OUT");
    out_ = outEnv != nullptr ? outEnv : ".";
    steps_ = splitSteps(std::getenv("GRADER_HARNESS_SCRIPT"));
    mark_ = reinterpret_cast<SpyMark>(dlsym(RTLD_DEFAULT, "grader_spy_mark"));
    events_ = std::fopen((out_ + "/events.jsonl").c_str(), "w");
    event("{\"event\":\"started\"}");
    waitTimer_.setSingleShot(true);
    connect(&waitTimer_, &QTimer::timeout, this, [this] { onWaitOver(); });
    waiting_ = Waiting::Window;
    waitTimer_.start(kNoWindowMs);
  }

 protected:
  bool eventFilter(QObject* object, QEvent* e) override {
    if (e->type() == QEvent::Show && widget_ == nullptr && object->isWidgetType()) {
      QWidget* shown = static_cast<QWidget*>(object);
      if (shown->isWindow()) onWindowShown(shown);
    }
    return false;
  }

 private:
  enum class Waiting { Nothing, Window, FirstFrame, Repaint, ForcedRepaint };

  void event(const std::string& line) {
    if (events_ == nullptr) return;
    std::fputs((line + "\n").c_str(), events_);
    std::fflush(events_);
  }

  void mark(const std::string& name) {
    if (mark_ != nullptr) mark_(name.c_str());
  }

  // A window is being shown (its children are already): the first with a GL widget is the one driven.
  void onWindowShown(QWidget* window) {
    QOpenGLWidget* gl = qobject_cast<QOpenGLWidget*>(window);
    if (gl == nullptr) gl = window->findChild<QOpenGLWidget*>();
    event("{\"event\":\"window\",\"class\":" + jsonText(window->metaObject()->className()) +
          ",\"gl\":" + (gl != nullptr ? jsonText(gl->metaObject()->className()) : std::string("null")) + "}");
    if (gl == nullptr) return;
    widget_ = gl;
    window->resize(512, 512);
    connect(widget_, &QOpenGLWidget::frameSwapped, this, [this] { onFrame(); });
    event("{\"event\":\"shown\"}");
    waiting_ = Waiting::FirstFrame;
    waitTimer_.start(kFirstFrameMs);
  }

  void onFrame() {
    ++frames_;
    if (waiting_ == Waiting::FirstFrame) {
      waitTimer_.stop();
      waiting_ = Waiting::Nothing;
      event("{\"event\":\"first-frame\"}");
      QTimer::singleShot(0, this, [this] { next(); });
    } else if (waiting_ == Waiting::Repaint || waiting_ == Waiting::ForcedRepaint) {
      waitTimer_.stop();
      event(std::string("{\"event\":\"repainted\",\"asked\":") + (waiting_ == Waiting::Repaint ? "true" : "false") + "}");
      waiting_ = Waiting::Nothing;
      QTimer::singleShot(0, this, [this] { next(); });
    }
  }

  void onWaitOver() {
    if (waiting_ == Waiting::Window) {
      event("{\"event\":\"no-gl-widget\"}");
      finish(3);
    } else if (waiting_ == Waiting::FirstFrame) {
      event("{\"event\":\"no-first-frame\"}");
      finish(4);
    } else if (waiting_ == Waiting::Repaint) {
      // The program did not ask for a repaint after the key: one is forced, so what it set is drawn.
      event("{\"event\":\"no-repaint\"}");
      waiting_ = Waiting::ForcedRepaint;
      widget_->update();
      waitTimer_.start(kForcedRepaintMs);
    } else if (waiting_ == Waiting::ForcedRepaint) {
      event("{\"event\":\"no-frame\"}");
      waiting_ = Waiting::Nothing;
      next();
    }
  }

  static int keyCode(const std::string& name) {
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return Qt::Key_A + (name[0] - 'A');
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return Qt::Key_A + (name[0] - 'a');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return Qt::Key_0 + (name[0] - '0');
    if (name == "Left") return Qt::Key_Left;
    if (name == "Right") return Qt::Key_Right;
    if (name == "Up") return Qt::Key_Up;
    if (name == "Down") return Qt::Key_Down;
    if (name == "PageUp") return Qt::Key_PageUp;
    if (name == "PageDown") return Qt::Key_PageDown;
    if (name == "Plus") return Qt::Key_Plus;
    if (name == "Minus") return Qt::Key_Minus;
    return 0;
  }

  void next() {
    if (step_ >= steps_.size()) {
      event("{\"event\":\"done\",\"frames\":" + std::to_string(frames_) + "}");
      mark("done");
      finish(0);
      return;
    }
    const std::string step = steps_[step_++];
    const std::size_t colon = step.find(':');
    const std::string kind = step.substr(0, colon);
    const std::string arg = colon == std::string::npos ? "" : step.substr(colon + 1);
    if (kind == "grab") {
      mark("grab:" + arg);
      const QImage image = widget_->grabFramebuffer();
      const std::string file = out_ + "/" + arg + ".png";
      const bool saved = image.save(QString::fromStdString(file), "PNG");
      event("{\"event\":\"grab\",\"name\":" + jsonText(arg) + ",\"saved\":" + (saved ? "true" : "false") + "}");
      QTimer::singleShot(0, this, [this] { next(); });
    } else if (kind == "key") {
      const int code = keyCode(arg);
      mark("key:" + arg);
      event("{\"event\":\"key\",\"key\":" + jsonText(arg) + "}");
      const QString text = arg.size() == 1 ? QString::fromStdString(arg).toLower() : QString();
      QKeyEvent press(QEvent::KeyPress, code, Qt::NoModifier, text);
      QKeyEvent release(QEvent::KeyRelease, code, Qt::NoModifier, text);
      QCoreApplication::sendEvent(widget_, &press);
      QCoreApplication::sendEvent(widget_, &release);
      waiting_ = Waiting::Repaint;
      waitTimer_.start(kRepaintMs);
    } else {
      event("{\"event\":\"bad-step\"}");
      QTimer::singleShot(0, this, [this] { next(); });
    }
  }

  void finish(int code) {
    if (events_ != nullptr) std::fclose(events_);
    events_ = nullptr;
    // Straight out (static destructors only: the GL spy ends its log): the student's destructors are not
    // what is graded, and must not hang the run.
    std::fflush(nullptr);
    std::exit(code);
  }

  std::string out_;
  std::vector<std::string> steps_;
  QOpenGLWidget* widget_ = nullptr;
  SpyMark mark_ = nullptr;
  std::FILE* events_ = nullptr;
  QTimer waitTimer_;
  Waiting waiting_ = Waiting::Nothing;
  std::size_t step_ = 0;
  int frames_ = 0;
};

void startGraderHarness() {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
  // Owned by the application: it lives as long as the event loop it drives.
  Harness* harness = new Harness;
  harness->setParent(QCoreApplication::instance());
  QCoreApplication::instance()->installEventFilter(harness);
}

}  // namespace

Q_COREAPP_STARTUP_FUNCTION(startGraderHarness)
