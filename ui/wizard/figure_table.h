#pragma once
// The wizard pages' read-only figure tables (fit, held-out validation, verification, heading
// validation): every row shown without scrolling at any window size.
class QTableWidget;

namespace magcal::ui {

inline constexpr int kFigureRowHeight = 24;  ///< px: one line of the default font with padding

/// Read-only, stretched columns, rows of `rowHeight` px, no scroll bars (a scroll bar would eat
/// the fixed height at small window sizes; columns shrink instead), row labels shown or hidden.
/// `headerHeight` > 0 fixes the header's height (two-line headers, whose size hint is taken
/// before the page shows); 0 keeps its size hint. Then fits the height to the rows.
void setUpFigureTable(QTableWidget* table, bool rowLabels, int rowHeight = kFigureRowHeight,
                      int headerHeight = 0);
/// Fixes the height to the header plus rowCount() rows (call again when the row count changes).
void fitFigureTableToRows(QTableWidget* table);

}  // namespace magcal::ui
