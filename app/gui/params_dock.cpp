#include "params_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace teleop::gui {

namespace {

constexpr double kSpinLimit = 1e9;  // editors accept out-of-range values so Apply can say why

QString tooltip(const ParamSpec& s) {
  QString t = QString::fromStdString(s.description);
  if (!s.unit.empty()) t += QStringLiteral("\nunit: ") + QString::fromStdString(s.unit);
  if (s.element_count() > 0 && s.type != ParamType::kBool && (s.min > -1e299 || s.max < 1e299)) {
    t += QStringLiteral("\nrange: %1 .. %2").arg(s.min).arg(s.max);
  }
  return t;
}

QDoubleSpinBox* number_box(const ParamSpec& s) {
  auto* b = new QDoubleSpinBox;
  // Wide enough for the table's own range (a Young's modulus is 3e9 Pa).
  b->setRange(std::min(-kSpinLimit, std::max(s.min, -1e15)),
              std::max(kSpinLimit, std::min(s.max, 1e15)));
  b->setDecimals(5);
  b->setKeyboardTracking(false);
  if (!s.unit.empty()) b->setSuffix(QStringLiteral(" ") + QString::fromStdString(s.unit));
  b->setToolTip(tooltip(s));
  b->setMinimumWidth(70);
  return b;
}

/// The box's value, or the exact value last written into it when the box still shows that value
/// (QDoubleSpinBox rounds to its decimals).
double exact_value(const QDoubleSpinBox* b) {
  const QVariant exact = b->property("exactValue");
  if (exact.isValid()) {
    const double x = exact.toDouble();
    if (std::abs(b->value() - x) <= 0.5 * std::pow(10.0, -b->decimals()) * (1.0 + 1e-9)) return x;
  }
  return b->value();
}

}  // namespace

ParamsPanel::ParamsPanel(const BlockRegistry& registry, QWidget* parent)
    : QWidget(parent), registry_(registry) {
  tabs_ = new QTabWidget(this);
  for (BlockKind k :
       {BlockKind::kDevice, BlockKind::kController, BlockKind::kFeedback, BlockKind::kRemote}) {
    Section s;
    s.kind = k;
    auto* page = new QWidget;
    auto* v = new QVBoxLayout(page);
    s.chooser = new QComboBox;
    for (const std::string& id : registry_.ids(k)) s.chooser->addItem(QString::fromStdString(id));
    s.chooser->setToolTip(tr("Plugin implementing the %1").arg(QLatin1String(to_string(k))));
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Plugin:")));
    row->addWidget(s.chooser, 1);
    v->addLayout(row);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    s.page = new QWidget;
    s.form = new QFormLayout(s.page);
    scroll->setWidget(s.page);
    v->addWidget(scroll, 1);
    tabs_->addTab(page, QString::fromLatin1(to_string(k)));
    sections_.push_back(std::move(s));
  }
  for (size_t i = 0; i < sections_.size(); ++i) {
    connect(sections_[i].chooser, &QComboBox::textActivated, this, [this, i](const QString& id) {
      PluginSection* ps = section_of(scenario_, sections_[i].kind);
      const bool same = ps && ps->plugin == id.toStdString();
      rebuild(sections_[i], id.toStdString(), same ? &ps->values : nullptr);
    });
  }
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* apply = new QPushButton(tr("Apply at next tick"), this);
  apply->setObjectName(QStringLiteral("applyParams"));
  connect(apply, &QPushButton::clicked, this, &ParamsPanel::apply_requested);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tabs_, 1);
  layout->addWidget(apply);
  layout->addWidget(status_);
}

PluginSection* ParamsPanel::section_of(Scenario& sc, BlockKind kind) const {
  switch (kind) {
    case BlockKind::kDevice:
      return &sc.device;
    case BlockKind::kController:
      return &sc.controller;
    case BlockKind::kFeedback:
      return &sc.feedback;
    case BlockKind::kRemote:
      return &sc.remote;
  }
  return nullptr;
}

void ParamsPanel::set_scenario(const Scenario& sc) {
  scenario_ = sc;
  for (Section& s : sections_) {
    PluginSection* ps = section_of(scenario_, s.kind);
    s.chooser->setCurrentText(QString::fromStdString(ps->plugin));
    rebuild(s, ps->plugin, &ps->values);
  }
  show_status(QString(), false);
}

void ParamsPanel::rebuild(Section& s, const std::string& plugin, const ParamValues* values) {
  while (s.form->rowCount() > 0) s.form->removeRow(0);
  s.editors.clear();
  const BlockRegistry::Entry* e = registry_.find(s.kind, plugin);
  if (!e) {
    s.form->addRow(new QLabel(tr("plugin '%1' is not loaded").arg(QString::fromStdString(plugin))));
    return;
  }
  auto* about =
      new QLabel(QString::fromStdString(e->info.description + " (v" + e->info.version + ")"));
  about->setWordWrap(true);
  s.form->addRow(about);
  const ParamValues defaults = ParamValues::defaults(e->info.params);
  for (const ParamSpec& spec : e->info.params) {
    Editor ed;
    ed.spec = spec;
    QWidget* w = nullptr;
    const int n = spec.element_count();
    if (spec.type == ParamType::kBool) {
      auto* c = new QCheckBox;
      ed.read = [c] { return ParamValue{ParamType::kBool, {c->isChecked() ? 1.0 : 0.0}, {}}; };
      ed.write = [c](const ParamValue& v) {
        c->setChecked(!v.numbers.empty() && v.numbers[0] != 0);
      };
      ed.set_text = [c](const QString& t) {
        c->setChecked(t == QLatin1String("true"));
        return true;
      };
      w = c;
    } else if (spec.type == ParamType::kInt) {
      auto* b = new QSpinBox;
      b->setRange(-1000000000, 1000000000);
      b->setKeyboardTracking(false);
      if (!spec.unit.empty()) b->setSuffix(QStringLiteral(" ") + QString::fromStdString(spec.unit));
      ed.read = [b] { return ParamValue{ParamType::kInt, {static_cast<double>(b->value())}, {}}; };
      ed.write = [b](const ParamValue& v) {
        if (!v.numbers.empty()) b->setValue(static_cast<int>(v.numbers[0]));
      };
      ed.set_text = [b](const QString& t) {
        bool ok = false;
        const int x = t.toInt(&ok);
        if (ok) b->setValue(x);
        return ok;
      };
      w = b;
    } else if (n > 0) {
      // scalar, vec3 (three boxes in a row), mat3 (3x3 grid)
      auto* holder = new QWidget;
      auto* grid = new QGridLayout(holder);
      grid->setContentsMargins(0, 0, 0, 0);
      std::vector<QDoubleSpinBox*> boxes;
      for (int i = 0; i < n; ++i) {
        auto* b = number_box(spec);
        if (n == 9) b->setSuffix(QString());
        boxes.push_back(b);
        grid->addWidget(b, n == 9 ? i / 3 : 0, n == 9 ? i % 3 : i);
      }
      const ParamType type = spec.type;
      // A box shows 5 decimals, but an untouched value must round-trip exactly (pi, 5.5e-5, 1e-8
      // would otherwise change on every Apply): each box keeps the exact value it was given and
      // returns it while its displayed value is still that value rounded.
      ed.read = [boxes, type] {
        ParamValue v{type, {}, {}};
        for (auto* b : boxes) v.numbers.push_back(exact_value(b));
        return v;
      };
      ed.write = [boxes](const ParamValue& v) {
        for (size_t i = 0; i < boxes.size() && i < v.numbers.size(); ++i) {
          boxes[i]->setValue(v.numbers[i]);
          boxes[i]->setProperty("exactValue", v.numbers[i]);
        }
      };
      ed.set_text = [boxes](const QString& t) {
        QString s = t;
        s.remove(QLatin1Char('[')).remove(QLatin1Char(']'));
        const QStringList parts = s.split(QLatin1Char(','), Qt::SkipEmptyParts);
        if (parts.size() != static_cast<int>(boxes.size())) return false;
        for (int i = 0; i < parts.size(); ++i)
          boxes[static_cast<size_t>(i)]->setValue(parts[i].trimmed().toDouble());
        return true;
      };
      w = holder;
    } else if (!spec.choices.empty()) {
      auto* c = new QComboBox;
      for (const auto& ch : spec.choices) c->addItem(QString::fromStdString(ch));
      const ParamType type = spec.type;
      ed.read = [c, type] { return ParamValue{type, {}, c->currentText().toStdString()}; };
      ed.write = [c](const ParamValue& v) { c->setCurrentText(QString::fromStdString(v.text)); };
      ed.set_text = [c](const QString& t) {
        c->setCurrentText(t);
        return c->currentText() == t;
      };
      w = c;
    } else {
      auto* l = new QLineEdit;
      const ParamType type = spec.type;
      ed.read = [l, type] { return ParamValue{type, {}, l->text().toStdString()}; };
      ed.write = [l](const ParamValue& v) { l->setText(QString::fromStdString(v.text)); };
      ed.set_text = [l](const QString& t) {
        l->setText(t);
        return true;
      };
      w = l;
    }
    w->setToolTip(tooltip(spec));
    ed.write(values && values->contains(spec.name) ? values->get(spec.name)
                                                   : defaults.get(spec.name));
    QString label = QString::fromStdString(spec.name);
    if (!spec.unit.empty() && n != 1)
      label += QStringLiteral(" (%1)").arg(QString::fromStdString(spec.unit));
    auto* l = new QLabel(label);
    l->setToolTip(tooltip(spec));
    s.form->addRow(l, w);
    s.editors.push_back(std::move(ed));
  }
}

bool ParamsPanel::edited(Scenario& out, QString& error) const {
  out = scenario_;
  for (const Section& s : sections_) {
    PluginSection* ps = section_of(out, s.kind);
    const std::string id = s.chooser->currentText().toStdString();
    const BlockRegistry::Entry* e = registry_.find(s.kind, id);
    if (!e) {
      error = tr("%1: plugin '%2' is not loaded")
                  .arg(QLatin1String(to_string(s.kind)), QString::fromStdString(id));
      return false;
    }
    ParamValues values = ParamValues::defaults(e->info.params);
    for (const Editor& ed : s.editors) {
      const ParamValue v = ed.read();
      const std::string why = check_value(ed.spec, v);
      if (!why.empty()) {
        error = QStringLiteral("%1.%2: %3")
                    .arg(QLatin1String(to_string(s.kind)), QString::fromStdString(ed.spec.name),
                         QString::fromStdString(why));
        return false;
      }
      values.set(ed.spec.name, v);
    }
    ps->plugin = id;
    ps->values = std::move(values);
  }
  return true;
}

bool ParamsPanel::set_value_text(const QString& key, const QString& text) {
  const int dot = key.indexOf(QLatin1Char('.'));
  const QString kind = key.left(dot);
  const std::string name = key.mid(dot + 1).toStdString();
  for (Section& s : sections_) {
    if (kind != QLatin1String(to_string(s.kind))) continue;
    for (Editor& ed : s.editors) {
      if (ed.spec.name == name) return ed.set_text(text);
    }
  }
  return false;
}

void ParamsPanel::show_status(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #c00; font-weight: bold") : QString());
}

}  // namespace teleop::gui
