#include "ui/report/report_document.h"

#include <QBuffer>
#include <QFont>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSvgGenerator>
#include <QTextLayout>
#include <algorithm>
#include <memory>
#include <stdexcept>

#include "core/io/atomic_write.h"

namespace magcal::report {

namespace {

// 300 dpi: the PDF is vector, this only sets the coordinate grid (1/300 in).
constexpr int kPdfDpi = 300;
// Point sizes: body 9.5 pt and tables 8.5 pt read well on A4; nothing below 8 pt (charts).
constexpr double kTitlePt = 16, kHeadingPt = 12, kBodyPt = 9.5, kTablePt = 8.5;
constexpr double kCellPadMm = 1.2, kBlockGapMm = 2.5, kChartGapMm = 5.0, kCaptionGapMm = 1.0;

QFont reportFont(double pointSize, bool bold = false) {
  QFont f;
  // DejaVu for Latin text, WenQuanYi Micro Hei (fonts-wqy-microhei) for the Chinese glyphs.
  f.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("WenQuanYi Micro Hei")});
  f.setPointSizeF(pointSize);
  f.setBold(bold);
  return f;
}

// Wraps at word boundaries, or anywhere in a word longer than the line (hashes, paths).
class WrappedText {
 public:
  WrappedText(const QString& text, const QFont& font, double width, QPaintDevice* device)
      : layout_(text, font, device) {
    QTextOption option;
    option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
    layout_.setTextOption(option);
    layout_.beginLayout();
    double y = 0;
    for (QTextLine line = layout_.createLine(); line.isValid(); line = layout_.createLine()) {
      line.setLineWidth(width);
      line.setPosition(QPointF(0, y));
      y += line.height();
    }
    layout_.endLayout();
    height_ = y;
  }
  double height() const { return height_; }
  void draw(QPainter& p, QPointF topLeft) const { layout_.draw(&p, topLeft); }

 private:
  QTextLayout layout_;
  double height_ = 0;
};

class PdfFlow {
 public:
  PdfFlow(QPaintDevice* device, QPainter* painter, const QString& footer, int totalPages)
      : device_(device), p_(painter), footer_(footer), total_(totalPages) {
    top_ = px(kMarginMm);
    bottom_ = px(kPageHeightMm - kMarginMm);
    left_ = px(kMarginMm);
    width_ = px(kPageWidthMm - 2 * kMarginMm);
    y_ = top_;
  }

  /// `next`: the block after this one (a heading stays with a whole chart row that follows it).
  void add(const Block& b, const Block* next) {
    switch (b.kind) {
      case Block::Kind::Title:
        text(b.text, reportFont(kTitlePt, true), b.color, 0);
        break;
      case Block::Kind::Heading:
        // Keep a heading with at least 35 mm of what follows it, or with the whole chart row
        // (a heading alone at the foot of a page, its chart on the next, reads as a gap).
        if (y_ > top_ && y_ + std::max(px(35), px(12) + chartRowHeight(next)) > bottom_) newPage();
        y_ += px(2);
        text(b.text, reportFont(kHeadingPt, true), b.color, 0);
        break;
      case Block::Kind::Paragraph:
        text(b.text, reportFont(kBodyPt, b.bold), b.color, 0);
        break;
      case Block::Kind::Table:
        table(b);
        break;
      case Block::Kind::Charts:
        charts(b);
        break;
    }
    y_ += px(kBlockGapMm);
  }

  void finish() {
    if (p_) drawFooter();
  }
  int pages() const { return page_ + 1; }
  const std::vector<ChartPlacement>& placements() const { return placements_; }

 private:
  double px(double mm) const { return mm / 25.4 * kPdfDpi; }
  double mm(double px) const { return px / kPdfDpi * 25.4; }

  void newPage() {
    if (p_) {
      drawFooter();
      static_cast<QPdfWriter*>(device_)->newPage();
    }
    ++page_;
    y_ = top_;
  }

  void drawFooter() {
    const QFont f = reportFont(8);
    const double baseline = px(kPageHeightMm - kFooterFromBottomMm);
    p_->setFont(f);
    p_->setPen(QColor(90, 90, 90));
    const QString number = QStringLiteral("%1 / %2").arg(page_ + 1).arg(total_);
    const double h = QFontMetricsF(f, device_).height();
    const QRectF line(left_, baseline - h, width_, h);
    p_->drawText(line, Qt::AlignRight | Qt::AlignBottom, number);
    p_->drawText(line.adjusted(0, 0, -px(20), 0),
                 Qt::AlignLeft | Qt::AlignBottom | Qt::TextSingleLine,
                 QFontMetricsF(f, device_).elidedText(footer_, Qt::ElideRight, width_ - px(22)));
  }

  void text(const QString& s, const QFont& font, const QColor& color, double indent) {
    const WrappedText t(s, font, width_ - indent, device_);
    if (y_ + t.height() > bottom_ && y_ > top_) newPage();
    if (p_) {
      p_->setPen(color);
      t.draw(*p_, QPointF(left_ + indent, y_));
    }
    y_ += t.height();
  }

  std::vector<double> columnWidths(const Block& b) const {
    const std::size_t n = b.rows.empty() ? 0 : static_cast<std::size_t>(b.rows.front().size());
    std::vector<double> w = b.widths;
    w.resize(n, 1.0);
    double sum = 0;
    for (double x : w) sum += x;
    for (double& x : w) x = x / sum * width_;
    return w;
  }

  double rowHeight(const QStringList& row, const std::vector<double>& widths, bool header) const {
    double h = 0;
    for (int c = 0; c < row.size() && c < static_cast<int>(widths.size()); ++c)
      h = std::max(h, WrappedText(row[c], reportFont(kTablePt, header),
                                  widths[c] - 2 * px(kCellPadMm), device_)
                          .height());
    return h + 2 * px(kCellPadMm);
  }

  void drawRow(const QStringList& row, const std::vector<double>& widths, bool header, double h) {
    if (!p_) return;
    double x = left_;
    p_->setPen(QPen(QColor(150, 150, 150), px(0.2)));
    for (int c = 0; c < static_cast<int>(widths.size()); ++c) {
      const QRectF cell(x, y_, widths[c], h);
      if (header) p_->fillRect(cell, QColor(232, 236, 242));
      p_->setPen(QPen(QColor(150, 150, 150), px(0.2)));
      p_->drawRect(cell);
      if (c < row.size()) {
        p_->setPen(Qt::black);
        WrappedText(row[c], reportFont(kTablePt, header), widths[c] - 2 * px(kCellPadMm), device_)
            .draw(*p_, QPointF(x + px(kCellPadMm), y_ + px(kCellPadMm)));
      }
      x += widths[c];
    }
  }

  void table(const Block& b) {
    if (b.rows.empty()) return;
    const auto widths = columnWidths(b);
    const double headerH = rowHeight(b.rows.front(), widths, true);
    // Header plus the first body row stay together.
    const double firstH = b.rows.size() > 1 ? rowHeight(b.rows[1], widths, false) : 0;
    if (y_ + headerH + firstH > bottom_ && y_ > top_) newPage();
    drawRow(b.rows.front(), widths, true, headerH);
    y_ += headerH;
    for (std::size_t r = 1; r < b.rows.size(); ++r) {
      const double h = rowHeight(b.rows[r], widths, false);
      if (y_ + h > bottom_) {
        newPage();
        drawRow(b.rows.front(), widths, true, headerH);
        y_ += headerH;
      }
      drawRow(b.rows[r], widths, false, h);
      y_ += h;
    }
  }

  double chartRowHeight(const Block* b) const {
    if (!b || b->kind != Block::Kind::Charts || b->charts.empty()) return 0;
    const int n = static_cast<int>(b->charts.size());
    const double w = (width_ - (n - 1) * px(kChartGapMm)) / n;
    double plotH = 0, captionH = 0;
    for (const auto& c : b->charts) {
      plotH = std::max(plotH, w * c.aspect);
      captionH = std::max(captionH, WrappedText(c.caption, reportFont(8), w, device_).height());
    }
    return plotH + captionH + px(kCaptionGapMm);
  }

  void charts(const Block& b) {
    const int n = static_cast<int>(b.charts.size());
    if (n == 0) return;
    const double w = (width_ - (n - 1) * px(kChartGapMm)) / n;
    double plotH = 0, captionH = 0;
    for (const auto& c : b.charts) {
      plotH = std::max(plotH, w * c.aspect);
      captionH = std::max(captionH, WrappedText(c.caption, reportFont(8), w, device_).height());
    }
    if (y_ + plotH + captionH + px(kCaptionGapMm) > bottom_ && y_ > top_) newPage();
    for (int i = 0; i < n; ++i) {
      const auto& c = b.charts[i];
      const QRectF area(left_ + i * (w + px(kChartGapMm)), y_, w, w * c.aspect);
      placements_.push_back(
          {page_, QRectF(mm(area.x()), mm(area.y()), mm(area.width()), mm(area.height())),
           c.seriesColor, c.caption});
      if (p_) {
        p_->save();
        p_->setClipRect(area);
        c.draw(*p_, area);
        p_->restore();
        p_->setPen(QColor(60, 60, 60));
        WrappedText(c.caption, reportFont(8), w, device_)
            .draw(*p_, QPointF(area.x(), area.bottom() + px(kCaptionGapMm)));
      }
    }
    y_ += plotH + px(kCaptionGapMm) + captionH;
  }

  QPaintDevice* device_;
  QPainter* p_;
  QString footer_;
  int total_;
  int page_ = 0;
  double top_, bottom_, left_, width_, y_;
  std::vector<ChartPlacement> placements_;
};

std::unique_ptr<QPdfWriter> makeWriter(QIODevice* device, const QString& title) {
  auto writer = std::make_unique<QPdfWriter>(device);
  writer->setResolution(kPdfDpi);
  writer->setPageSize(QPageSize(QPageSize::A4));
  writer->setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
  writer->setTitle(title);
  writer->setCreator(QStringLiteral("MagCal Workstation"));
  return writer;
}

QString svgOf(const Chart& c, double widthPx) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  const QSize size(static_cast<int>(widthPx), static_cast<int>(widthPx * c.aspect));
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  svg.setTitle(c.caption);
  {
    QPainter p(&svg);
    c.draw(p, QRectF(QPointF(0, 0), QSizeF(size)));
  }
  QString text = QString::fromUtf8(bytes);
  const int start = text.indexOf(QLatin1String("<svg"));
  if (start > 0) text = text.mid(start);
  // Scale with the page: the viewBox keeps the drawing's proportions.
  text.replace(QRegularExpression(QStringLiteral("<svg width=\"[^\"]*\" height=\"[^\"]*\"")),
               QStringLiteral("<svg style=\"width:100%;height:auto\""));
  return text;
}

QString esc(const QString& s) { return s.toHtmlEscaped(); }

}  // namespace

Block titleBlock(const QString& text) {
  Block b;
  b.kind = Block::Kind::Title;
  b.text = text;
  return b;
}
Block headingBlock(const QString& text) {
  Block b;
  b.kind = Block::Kind::Heading;
  b.text = text;
  b.color = QColor(20, 50, 100);
  return b;
}
Block paragraphBlock(const QString& text, QColor color, bool bold) {
  Block b;
  b.text = text;
  b.color = color;
  b.bold = bold;
  return b;
}
Block tableBlock(std::vector<QStringList> rows, std::vector<double> widths) {
  Block b;
  b.kind = Block::Kind::Table;
  b.rows = std::move(rows);
  b.widths = std::move(widths);
  return b;
}
Block chartsBlock(std::vector<Chart> charts) {
  Block b;
  b.kind = Block::Kind::Charts;
  b.charts = std::move(charts);
  return b;
}

PdfLayout writePdf(const Document& d, const QString& path) {
  // Rendered in memory, then written by io::writeFileAtomically: QPdfWriter does not report a
  // failed write (a full disk would leave a truncated PDF under the name), the atomic writer does
  // (path and reason) and leaves the previous file untouched.
  PdfLayout layout;
  QByteArray bytes;
  try {
    bytes = renderPdf(d, &layout);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.toStdString() + ": " + e.what());
  }
  io::writeFileAtomically(path.toStdString(), std::string(bytes.constData(), bytes.size()));
  return layout;
}

QByteArray renderPdf(const Document& d, PdfLayout* layout) {
  // Pass 1 measures (page count for "n / N"), pass 2 paints with the same breaks.
  int pages = 0;
  {
    QBuffer scratch;
    scratch.open(QIODevice::WriteOnly);
    auto measureDevice = makeWriter(&scratch, d.title);
    PdfFlow measure(measureDevice.get(), nullptr, d.footer, 0);
    for (std::size_t i = 0; i < d.blocks.size(); ++i)
      measure.add(d.blocks[i], i + 1 < d.blocks.size() ? &d.blocks[i + 1] : nullptr);
    pages = measure.pages();
  }
  QByteArray bytes;
  {
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    auto writer = makeWriter(&buffer, d.title);
    QPainter painter;
    if (!painter.begin(writer.get())) throw std::runtime_error("cannot render the PDF report");
    painter.setRenderHint(QPainter::Antialiasing);
    PdfFlow flow(writer.get(), &painter, d.footer, pages);
    for (std::size_t i = 0; i < d.blocks.size(); ++i)
      flow.add(d.blocks[i], i + 1 < d.blocks.size() ? &d.blocks[i + 1] : nullptr);
    flow.finish();
    painter.end();
    if (layout) {
      layout->pages = flow.pages();
      layout->charts = flow.placements();
    }
  }
  return bytes;
}

QString toHtml(const Document& d) {
  // 174 mm of content at 96 px/in: the SVGs get the pixel size the PDF gives them.
  const double contentPx = (kPageWidthMm - 2 * kMarginMm) / 25.4 * 96;
  QString h;
  h += QStringLiteral(
           "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>%1</title><style>"
           "body{font-family:'DejaVu Sans','WenQuanYi Micro Hei',sans-serif;font-size:10pt;"
           "max-width:174mm;margin:18mm auto;color:#000}"
           "h1{font-size:16pt} h2{font-size:12pt;color:#143264;margin-top:1.2em}"
           "table{border-collapse:collapse;width:100%;font-size:8.5pt;margin:0.4em 0}"
           "th,td{border:1px solid #969696;padding:3px 5px;text-align:left;vertical-align:top;"
           "overflow-wrap:anywhere}"
           "th{background:#e8ecf2} .charts{display:flex;gap:5mm} .chart{flex:1}"
           ".caption{font-size:8pt;color:#3c3c3c} footer{font-size:8pt;color:#5a5a5a;"
           "margin-top:2em}</style></head><body>\n")
           .arg(esc(d.title));
  for (const auto& b : d.blocks) {
    const QString color = b.color.name();
    switch (b.kind) {
      case Block::Kind::Title:
        h += QStringLiteral("<h1>%1</h1>\n").arg(esc(b.text));
        break;
      case Block::Kind::Heading:
        h += QStringLiteral("<h2>%1</h2>\n").arg(esc(b.text));
        break;
      case Block::Kind::Paragraph:
        h += QStringLiteral("<p style=\"color:%1%2\">%3</p>\n")
                 .arg(color, b.bold ? QStringLiteral(";font-weight:bold") : QString(), esc(b.text));
        break;
      case Block::Kind::Table: {
        h += QStringLiteral("<table>\n");
        for (std::size_t r = 0; r < b.rows.size(); ++r) {
          h += QStringLiteral("<tr>");
          for (const auto& cell : b.rows[r])
            h += (r == 0 ? QStringLiteral("<th>%1</th>") : QStringLiteral("<td>%1</td>"))
                     .arg(esc(cell));
          h += QStringLiteral("</tr>\n");
        }
        h += QStringLiteral("</table>\n");
        break;
      }
      case Block::Kind::Charts: {
        const int n = static_cast<int>(b.charts.size());
        const double w = (contentPx - (n - 1) * kChartGapMm / 25.4 * 96) / std::max(n, 1);
        h += QStringLiteral("<div class=\"charts\">\n");
        for (const auto& c : b.charts)
          h += QStringLiteral(
                   "<figure class=\"chart\" style=\"margin:0\">%1"
                   "<figcaption class=\"caption\">%2</figcaption></figure>\n")
                   .arg(svgOf(c, w), esc(c.caption));
        h += QStringLiteral("</div>\n");
        break;
      }
    }
  }
  h += QStringLiteral("<footer>%1</footer>\n</body></html>\n").arg(esc(d.footer));
  return h;
}

}  // namespace magcal::report
