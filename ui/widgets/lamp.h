#pragma once
// A round indicator lamp with a caption, as in the paper's Fig. 2 ("Obstacle Detected", "Movable"): lit in
// its colour or dark grey. Also used for the link state (green up, amber waiting, red lost).
//   auto* lamp = new Lamp(tr("Obstacle Detected"), QColor(230, 60, 40));  lamp->setOn(true);

#include <QColor>
#include <QWidget>

namespace ers::ui {

class Lamp : public QWidget {
    Q_OBJECT
  public:
    explicit Lamp(const QString& caption, QColor on_colour = QColor(60, 200, 80), QWidget* parent = nullptr);
    void setOn(bool on);
    bool isOn() const { return on_; }
    /// Lit in `colour` (overrides the on colour; used for three-state lamps).
    void setColour(QColor colour);
    QString caption() const { return caption_; }
    void setCaption(const QString& caption);
    QSize sizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    QString caption_;
    QColor on_colour_;
    QColor colour_;
    bool on_ = false;
};

}  // namespace ers::ui
