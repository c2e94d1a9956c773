#include "text_fit.h"

#include <QAbstractSpinBox>
#include <QLineEdit>
#include <QStyle>
#include <QStyleOptionFrame>
#include <QStyleOptionSpinBox>

namespace zermelo::ui {

namespace {
// QLineEdit's own horizontal margin on each side of its text (qlineedit_p.h), and room for the
// cursor after the last character.
constexpr int kLineEditMargin = 2;
constexpr int kCursorRoom = 2;
constexpr int kTrialWidth = 1000;
} // namespace

int spinBoxWidthFor(const QAbstractSpinBox& box, const QString& text)
{
    box.ensurePolished();
    // The style's frame and buttons: how much narrower than the box its edit field is, at a
    // trial width (the styles lay the field out as the box less fixed parts).
    QStyleOptionSpinBox opt;
    opt.initFrom(&box);
    opt.rect = QRect(0, 0, kTrialWidth, box.sizeHint().height());
    opt.frame = box.hasFrame();
    opt.buttonSymbols = box.buttonSymbols();
    opt.subControls = QStyle::SC_SpinBoxFrame | QStyle::SC_SpinBoxEditField;
    if (box.buttonSymbols() != QAbstractSpinBox::NoButtons)
        opt.subControls |= QStyle::SC_SpinBoxUp | QStyle::SC_SpinBoxDown;
    const QRect field = box.style()->subControlRect(QStyle::CC_SpinBox, &opt, QStyle::SC_SpinBoxEditField, &box);
    const int around = kTrialWidth - field.width();
    int margins = 2 * kLineEditMargin + kCursorRoom;
    if (const auto* edit = box.findChild<QLineEdit*>()) {
        const QMargins m = edit->textMargins();
        const QMargins c = edit->contentsMargins();
        margins += m.left() + m.right() + c.left() + c.right();
    }
    return box.fontMetrics().horizontalAdvance(text) + margins + around;
}

void fitSpinBoxTo(QAbstractSpinBox& box, const QString& text) { box.setMinimumWidth(spinBoxWidthFor(box, text)); }

int lineEditWidthFor(const QLineEdit& edit, const QString& text)
{
    edit.ensurePolished();
    // As QLineEdit::sizeHint measures its own width, for this text instead of 17 x's.
    const QMargins m = edit.textMargins();
    const QMargins c = edit.contentsMargins();
    const int w = edit.fontMetrics().horizontalAdvance(text) + 2 * kLineEditMargin + kCursorRoom + m.left() + m.right()
        + c.left() + c.right();
    QStyleOptionFrame opt;
    opt.initFrom(&edit);
    opt.lineWidth = edit.hasFrame() ? edit.style()->pixelMetric(QStyle::PM_DefaultFrameWidth, &opt, &edit) : 0;
    opt.midLineWidth = 0;
    opt.state |= QStyle::State_Sunken;
    return edit.style()->sizeFromContents(QStyle::CT_LineEdit, &opt, QSize(w, edit.sizeHint().height()), &edit).width();
}

} // namespace zermelo::ui
