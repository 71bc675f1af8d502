#include "params_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace teleop::gui {

namespace {

// Appended to a live parameter's name in the editor.
const QString kLiveMark = QStringLiteral(" ⚡");

QString range_text(const ParamSpec& s) {
  if (!s.choices.empty()) {
    QStringList c;
    for (const auto& x : s.choices) c << QString::fromStdString(x);
    return c.join(QStringLiteral(", "));
  }
  if (s.element_count() > 0 && s.type != ParamType::kBool && (s.min > -1e299 || s.max < 1e299))
    return QStringLiteral("%1 .. %2")
        .arg(QString::fromStdString(format_double(s.min)),
             QString::fromStdString(format_double(s.max)));
  return {};
}

QString tooltip(const ParamSpec& s) {
  QString t = QStringLiteral("<b>%1</b> (%2)<br>%3")
                  .arg(QString::fromStdString(s.name), QLatin1String(to_string(s.type)),
                       QString::fromStdString(s.description).toHtmlEscaped());
  if (!s.unit.empty()) t += QStringLiteral("<br>unit: ") + QString::fromStdString(s.unit);
  if (const QString r = range_text(s); !r.isEmpty()) t += QStringLiteral("<br>range: ") + r;
  if (s.live) t += QStringLiteral("<br><i>applies live: no rebuild, the run goes on</i>");
  return t;
}

/// "a, b, c" (rows separated by "; " for a matrix), shortest round-trip numbers.
QString numbers_text(const ParamSpec& spec, const std::vector<double>& n) {
  QString t;
  for (size_t i = 0; i < n.size(); ++i) {
    if (i > 0)
      t += (spec.element_count() == 9 && i % 3 == 0) ? QStringLiteral("; ") : QStringLiteral(", ");
    t += spec.type == ParamType::kInt ? QString::number(static_cast<long long>(n[i]))
                                      : QString::fromStdString(format_double(n[i]));
  }
  return t;
}

/// Parses `text` into `n` numbers; false and the reason when it does not parse.
bool parse_numbers(const QString& text, int n, std::vector<double>& out, std::string& why) {
  QString s = text;
  s.remove(QLatin1Char('[')).remove(QLatin1Char(']')).replace(QLatin1Char(';'), QLatin1Char(','));
  const QStringList parts = s.split(QLatin1Char(','), Qt::SkipEmptyParts);
  if (parts.size() != n) {
    why = n == 1 ? "expected one number" : "expected " + std::to_string(n) + " numbers";
    return false;
  }
  out.clear();
  for (const QString& p : parts) {
    bool ok = false;
    const double x = p.trimmed().toDouble(&ok);
    if (!ok) {
      why = "'" + p.trimmed().toStdString() + "' is not a number";
      return false;
    }
    out.push_back(x);
  }
  return true;
}

}  // namespace

ParamsPanel::ParamsPanel(const BlockRegistry& registry, QWidget* parent)
    : QWidget(parent), registry_(registry) {
  tabs_ = new QTabWidget(this);
  tabs_->setDocumentMode(true);
  for (BlockKind k :
       {BlockKind::kDevice, BlockKind::kController, BlockKind::kFeedback, BlockKind::kRemote}) {
    Section s;
    s.kind = k;
    auto* page = new QWidget;
    auto* v = new QVBoxLayout(page);
    v->setContentsMargins(2, 2, 2, 2);
    s.chooser = new QComboBox;
    for (const std::string& id : registry_.ids(k)) s.chooser->addItem(QString::fromStdString(id));
    s.chooser->setToolTip(tr("Plugin implementing the %1").arg(QLatin1String(to_string(k))));
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Plugin:")));
    row->addWidget(s.chooser, 1);
    v->addLayout(row);
    s.about = new QLabel;
    s.about->setWordWrap(true);
    v->addWidget(s.about);
    s.tree = new QTreeWidget;
    s.tree->setObjectName(QStringLiteral("params_%1").arg(QLatin1String(to_string(k))));
    s.tree->setColumnCount(3);
    s.tree->setHeaderLabels({tr("Parameter"), tr("Value"), tr("Unit")});
    s.tree->setRootIsDecorated(false);
    s.tree->setIndentation(8);
    s.tree->setUniformRowHeights(false);
    s.tree->setSelectionMode(QAbstractItemView::NoSelection);
    s.tree->header()->setStretchLastSection(false);
    s.tree->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    s.tree->header()->setSectionResizeMode(1, QHeaderView::Stretch);
    s.tree->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    v->addWidget(s.tree, 1);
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
  status_->setObjectName(QStringLiteral("paramsStatus"));
  status_->setWordWrap(true);
  auto* apply = new QPushButton(tr("Apply at next tick"), this);
  apply->setObjectName(QStringLiteral("applyParams"));
  apply->setToolTip(
      tr("Validate every value. When only ⚡ keys changed they apply between two ticks and the "
         "run goes on; any other change rebuilds the session, which restarts from t = 0."));
  auto* legend =
      new QLabel(tr("⚡ applies live, the run goes on; other keys restart the run"), this);
  legend->setObjectName(QStringLiteral("paramsLegend"));
  legend->setWordWrap(true);
  legend->setMinimumHeight(legend->fontMetrics().height() + 2);
  connect(apply, &QPushButton::clicked, this, &ParamsPanel::apply_requested);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tabs_, 1);
  layout->addWidget(legend);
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
    case BlockKind::kTransport:
      return nullptr;  // the transport: section is a fixed section, not a plugin section
  }
  return nullptr;
}

QTreeWidget* ParamsPanel::tree(BlockKind kind) const {
  for (const Section& s : sections_)
    if (s.kind == kind) return s.tree;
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

QString ParamsPanel::validate(const Section& s, const Editor& ed) const {
  ParamValue v;
  std::string why;
  if (ed.read(v, why)) why = check_value(ed.spec, v);
  const QString reason = QString::fromStdString(why);
  ed.error_item->setText(0, reason.isEmpty() ? QString() : QStringLiteral("⚠ ") + reason);
  ed.error_item->setHidden(reason.isEmpty());
  ed.widget->setStyleSheet(reason.isEmpty() ? QString()
                                            : QStringLiteral("background: #ffd8d8; color: #900"));
  ed.item->setForeground(0,
                         reason.isEmpty() ? s.tree->palette().text() : QBrush(QColor(170, 0, 0)));
  return reason;
}

void ParamsPanel::rebuild(Section& s, const std::string& plugin, const ParamValues* values) {
  for (const Editor& ed : s.editors) ed.widget->disconnect(this);  // they point into editors
  s.tree->clear();
  s.editors.clear();
  const BlockRegistry::Entry* e = registry_.find(s.kind, plugin);
  if (!e) {
    s.about->setText(tr("plugin '%1' is not loaded").arg(QString::fromStdString(plugin)));
    return;
  }
  s.about->setText(QString::fromStdString(e->info.description + " (v" + e->info.version + ")"));
  const ParamValues defaults = ParamValues::defaults(e->info.params);
  s.editors.reserve(e->info.params.size());
  for (const ParamSpec& spec : e->info.params) {
    Editor ed;
    ed.spec = spec;
    const ParamType type = spec.type;
    const int n = spec.element_count();
    if (type == ParamType::kBool) {
      auto* c = new QCheckBox;
      ed.read = [c](ParamValue& v, std::string&) {
        v = {ParamType::kBool, {c->isChecked() ? 1.0 : 0.0}, {}};
        return true;
      };
      ed.write = [c](const ParamValue& v) {
        c->setChecked(!v.numbers.empty() && v.numbers[0] != 0);
      };
      ed.set_text = [c](const QString& t) {
        c->setChecked(t == QLatin1String("true"));
        return true;
      };
      ed.text = [c] { return c->isChecked() ? QStringLiteral("true") : QStringLiteral("false"); };
      ed.widget = c;
    } else if (!spec.choices.empty()) {
      auto* c = new QComboBox;
      for (const auto& ch : spec.choices) c->addItem(QString::fromStdString(ch));
      ed.read = [c, type](ParamValue& v, std::string&) {
        v = {type, {}, c->currentText().toStdString()};
        return true;
      };
      ed.write = [c](const ParamValue& v) { c->setCurrentText(QString::fromStdString(v.text)); };
      ed.set_text = [c](const QString& t) {
        c->setCurrentText(t);
        return c->currentText() == t;
      };
      ed.text = [c] { return c->currentText(); };
      ed.widget = c;
    } else {
      // Numbers and text alike are typed: a number keeps its exact value (shortest round-trip
      // text), vectors and matrices are one line.
      auto* l = new QLineEdit;
      if (n > 0) {
        ed.read = [l, type, n](ParamValue& v, std::string& why) {
          v = {type, {}, {}};
          return parse_numbers(l->text(), n, v.numbers, why);
        };
        ed.write = [l, spec](const ParamValue& v) {
          l->setText(numbers_text(spec, v.numbers));
          l->setCursorPosition(0);
        };
      } else {
        ed.read = [l, type](ParamValue& v, std::string&) {
          v = {type, {}, l->text().toStdString()};
          return true;
        };
        ed.write = [l, type](const ParamValue& v) {
          l->setText(QString::fromStdString(v.text));
          // A path shows its end (the file name); the tooltip has the parameter's description.
          l->setCursorPosition(type == ParamType::kPath ? l->text().size() : 0);
        };
      }
      ed.set_text = [l](const QString& t) {
        l->setText(t);
        return true;
      };
      ed.text = [l] { return l->text(); };
      ed.widget = l;
    }
    ed.widget->setToolTip(tooltip(spec));
    ed.item = new QTreeWidgetItem(s.tree);
    // A live parameter (ParamSpec::live) applies at the next tick without a rebuild.
    ed.item->setText(0, QString::fromStdString(spec.name) + (spec.live ? kLiveMark : QString()));
    ed.item->setText(2, QString::fromStdString(spec.unit));
    for (int c = 0; c < 3; ++c) ed.item->setToolTip(c, tooltip(spec));
    s.tree->setItemWidget(ed.item, 1, ed.widget);
    ed.error_item = new QTreeWidgetItem(ed.item);
    ed.error_item->setFirstColumnSpanned(true);
    ed.error_item->setForeground(0, QColor(180, 0, 0));
    ed.error_item->setHidden(true);
    ed.item->setExpanded(true);
    ed.write(values && values->contains(spec.name) ? values->get(spec.name)
                                                   : defaults.get(spec.name));
    s.editors.push_back(std::move(ed));
  }
  // Check each value as it is typed or chosen (the editors live as long as their rows).
  for (size_t i = 0; i < s.editors.size(); ++i) {
    const Editor* ed = &s.editors[i];
    const Section* sec = &s;
    auto check = [this, sec, ed] { validate(*sec, *ed); };
    if (auto* l = qobject_cast<QLineEdit*>(ed->widget))
      connect(l, &QLineEdit::textChanged, this, check);
    if (auto* c = qobject_cast<QComboBox*>(ed->widget))
      connect(c, &QComboBox::currentTextChanged, this, check);
    validate(s, *ed);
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
      if (const QString why = validate(s, ed); !why.isEmpty()) {
        error =
            QStringLiteral("%1.%2: %3")
                .arg(QLatin1String(to_string(s.kind)), QString::fromStdString(ed.spec.name), why);
        return false;
      }
      ParamValue v;
      std::string unused;
      ed.read(v, unused);
      values.set(ed.spec.name, v);
    }
    ps->plugin = id;
    ps->values = std::move(values);
  }
  return true;
}

const ParamsPanel::Editor* ParamsPanel::find(const QString& key, const Section** section) const {
  const int dot = key.indexOf(QLatin1Char('.'));
  const QString kind = key.left(dot);
  const std::string name = key.mid(dot + 1).toStdString();
  for (const Section& s : sections_) {
    if (kind != QLatin1String(to_string(s.kind))) continue;
    for (const Editor& ed : s.editors) {
      if (ed.spec.name != name) continue;
      if (section) *section = &s;
      return &ed;
    }
  }
  return nullptr;
}

bool ParamsPanel::set_value_text(const QString& key, const QString& text) {
  const Section* s = nullptr;
  const Editor* ed = find(key, &s);
  if (!ed || !ed->set_text(text)) return false;
  validate(*s, *ed);
  return true;
}

bool ParamsPanel::marked_live(const QString& key) const {
  const Editor* ed = find(key);
  return ed && ed->item->text(0).endsWith(kLiveMark);
}

QString ParamsPanel::inline_error(const QString& key) const {
  const Editor* ed = find(key);
  return ed && !ed->error_item->isHidden() ? ed->error_item->text(0) : QString();
}

QString ParamsPanel::value_text(const QString& key) const {
  const Editor* ed = find(key);
  return ed ? ed->text() : QString();
}

QString ParamsPanel::status_text() const { return status_->text(); }

void ParamsPanel::show_status(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #c00; font-weight: bold") : QString());
}

}  // namespace teleop::gui
