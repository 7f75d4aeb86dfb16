#pragma once
// A report as a list of blocks (headings, paragraphs, tables, rows of vector charts) and its two
// renderings from that one list: an A4 PDF laid out with QPainter (every block wrapped or placed
// inside the margins, tables broken between rows with their header repeated, page numbers) and
// an HTML page with the same charts as inline SVG.
#include <QColor>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

class QPainter;

namespace magcal::report {

struct Chart {
  QString caption;
  double aspect = 0.75;  ///< height / width of the plot area
  QColor seriesColor;    ///< the colour every non-empty chart plots with (tests look for it)
  std::function<void(QPainter&, const QRectF&)> draw;
};

struct Block {
  enum class Kind { Title, Heading, Paragraph, Table, Charts };
  Kind kind = Kind::Paragraph;
  QString text;  ///< Title, Heading, Paragraph
  QColor color = Qt::black;
  bool bold = false;
  std::vector<QStringList> rows;  ///< Table: the first row is the header
  std::vector<double> widths;     ///< Table: relative column widths (empty: equal)
  std::vector<Chart> charts;      ///< Charts: drawn side by side
};

struct Document {
  QString title;   ///< HTML <title>, PDF document name
  QString footer;  ///< left part of every page footer (the page number goes right)
  std::vector<Block> blocks;
};

/// Where a chart's plot area landed: page (0-based) and rectangle in mm from the page's top left.
struct ChartPlacement {
  int page = 0;
  QRectF rectMm;
  QColor seriesColor;
  QString caption;
};

struct PdfLayout {
  int pages = 0;
  std::vector<ChartPlacement> charts;
};

/// Page geometry of the PDF (A4 portrait), mm.
inline constexpr double kPageWidthMm = 210.0, kPageHeightMm = 297.0;
/// 18 mm margins: inside ISO 216 printers' unprintable band (~5 mm) with room for the footer,
/// which sits 11 mm above the bottom edge (outside the 8 mm band the tests keep white).
inline constexpr double kMarginMm = 18.0, kFooterFromBottomMm = 11.0;

/// Writes the PDF to path (temporary name, then rename); throws std::runtime_error naming it.
PdfLayout writePdf(const Document& document, const QString& path);
/// The PDF's bytes (for a caller writing it with other files as one set); `layout` if given
/// receives where everything landed.
[[nodiscard]] QByteArray renderPdf(const Document& document, PdfLayout* layout = nullptr);
[[nodiscard]] QString toHtml(const Document& document);

/// Block constructors.
Block titleBlock(const QString& text);
Block headingBlock(const QString& text);
Block paragraphBlock(const QString& text, QColor color = Qt::black, bool bold = false);
Block tableBlock(std::vector<QStringList> rows, std::vector<double> widths = {});
Block chartsBlock(std::vector<Chart> charts);

}  // namespace magcal::report
