#include "ui/wizard/figure_table.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVariant>
#include <algorithm>

namespace magcal::ui {

namespace {
const char* const kFixedHeader = "magcalFigureHeader";  ///< the header height given, if any
}

void setUpFigureTable(QTableWidget* table, bool rowLabels, int rowHeight, int headerHeight) {
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table->verticalHeader()->setVisible(rowLabels);
  table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  table->verticalHeader()->setMinimumSectionSize(std::min(rowHeight, 18));
  table->verticalHeader()->setDefaultSectionSize(rowHeight);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  if (headerHeight > 0) {
    table->horizontalHeader()->setFixedHeight(headerHeight);
    table->setProperty(kFixedHeader, headerHeight);
  }
  fitFigureTableToRows(table);
}

void fitFigureTableToRows(QTableWidget* table) {
  const QVariant fixed = table->property(kFixedHeader);
  const int header =
      fixed.isValid() ? fixed.toInt() : table->horizontalHeader()->sizeHint().height();
  table->setFixedHeight(header + table->rowCount() * table->verticalHeader()->defaultSectionSize() +
                        2 * table->frameWidth() + 4);
}

}  // namespace magcal::ui
