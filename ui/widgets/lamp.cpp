#include "lamp.h"

#include <QPainter>

namespace ers::ui {

Lamp::Lamp(const QString& caption, QColor on_colour, QWidget* parent)
    : QWidget(parent), caption_(caption), on_colour_(on_colour), colour_(on_colour) {
    setAccessibleName(caption);
    setSizePolicy(QSizePolicy::Minimum, QSizePolicy::Fixed);  // never narrower than its caption
}

void Lamp::setOn(bool on) {
    if (on == on_ && colour_ == on_colour_) return;
    on_ = on;
    colour_ = on_colour_;
    update();
}

void Lamp::setColour(QColor colour) {
    on_ = true;
    colour_ = colour;
    update();
}

void Lamp::setCaption(const QString& caption) {
    caption_ = caption;
    setAccessibleName(caption);
    updateGeometry();
    update();
}

QSize Lamp::sizeHint() const {
    QFont bold = font();
    bold.setBold(true);  // lit lamps draw their caption in bold: size for that
    const QFontMetrics fm(bold);
    return {fm.height() * 2 + fm.horizontalAdvance(caption_) + 12, fm.height() * 2};
}

void Lamp::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const int d = height() - 6;
    const QRectF circle(3, 3, d, d);
    QRadialGradient g(circle.center() - QPointF(d * 0.15, d * 0.15), d * 0.7);
    const QColor base = on_ ? colour_ : QColor(70, 70, 70);
    g.setColorAt(0, base.lighter(on_ ? 160 : 120));
    g.setColorAt(1, base.darker(on_ ? 110 : 130));
    p.setBrush(g);
    p.setPen(QPen(QColor(30, 30, 30), 1));
    p.drawEllipse(circle);
    p.setPen(palette().color(QPalette::WindowText));
    QFont f = font();
    f.setBold(on_);
    p.setFont(f);
    p.drawText(QRectF(d + 10, 0, width() - d - 10, height()), Qt::AlignVCenter | Qt::AlignLeft, caption_);
}

}  // namespace ers::ui
