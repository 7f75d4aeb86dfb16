// Box outline and end labels of the 3-D view (see box_axes.h).
#include "ui/box_axes.h"

#include <vtkActor.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace magcal::ui {

namespace {

constexpr int kLabelFontPx = 13;
// How far labels sit from the box, as a fraction of its largest span: clear of the lines at the
// view's usual zoom (the camera fits the box), close enough to read as belonging to them.
constexpr double kLabelGap = 0.08;
constexpr int kTitleFontPx = 14;

// Enough decimals to tell the ends of a span apart at a tenth of it: 0 for spans of 10 and more.
int decimalsFor(double span) {
  return span > 0 ? std::clamp(static_cast<int>(std::ceil(-std::log10(span / 10))), 0, 6) : 0;
}

std::string formatValue(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value == 0 ? 0.0 : value);  // no "-0"
  return text;
}

void styleText(vtkTextActor* text, int fontPx, bool bold) {
  vtkTextProperty* p = text->GetTextProperty();
  p->SetFontSize(fontPx);
  p->SetBold(bold);
  p->SetColor(0.15, 0.15, 0.15);
  p->SetJustificationToCentered();
  p->SetVerticalJustificationToCentered();
  // Screen-space text anchored at a world point: drawn in the overlay pass, unlike 3-D text
  // (translucent textures made every frame pay for a depth-sorted translucent pass: frames of
  // the growing cloud went from 11 to 25 ms in bench_view).
  text->GetPositionCoordinate()->SetCoordinateSystemToWorld();
}

}  // namespace

struct BoxAxes::Internals {
  vtkNew<vtkOutlineSource> outline;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> box;
  std::array<std::array<vtkNew<vtkTextActor>, 2>, 3> ends;
  std::array<vtkNew<vtkTextActor>, 3> titles;
  Bounds bounds{};
  int corner = 0;  // bit k set: the labelled corner is at the maximum of axis k
};

BoxAxes::BoxAxes(vtkRenderer* renderer) : d_(std::make_unique<Internals>()) {
  d_->outline->SetBounds(0, 0, 0, 0, 0, 0);
  d_->mapper->SetInputConnection(d_->outline->GetOutputPort());
  d_->box->SetMapper(d_->mapper);
  d_->box->GetProperty()->SetColor(0.35, 0.35, 0.35);
  d_->box->UseBoundsOff();  // see ui/axes_grid.h: the box must not widen itself
  d_->box->SetVisibility(false);
  renderer->AddActor(d_->box);
  for (auto& axis : d_->ends)
    for (auto& end : axis) {
      styleText(end, kLabelFontPx, false);
      end->SetVisibility(false);
      renderer->AddActor2D(end);
    }
  for (auto& title : d_->titles) {
    styleText(title, kTitleFontPx, true);
    title->SetVisibility(false);
    renderer->AddActor2D(title);
  }
  setUnit("");
}

BoxAxes::~BoxAxes() = default;

void BoxAxes::setBounds(const Bounds& bounds) {
  if (bounds == d_->bounds) return;
  d_->bounds = bounds;
  Bounds b = bounds;
  d_->outline->SetBounds(b.data());
  placeLabels();
}

void BoxAxes::setUnit(const std::string& unit) {
  static const char* const kNames[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a)
    d_->titles[static_cast<std::size_t>(a)]->SetInput(
        unit.empty() ? kNames[a] : (std::string(kNames[a]) + " (" + unit + ")").c_str());
}

void BoxAxes::followCamera(vtkRenderer* renderer) {
  const Bounds& b = d_->bounds;
  if (!(b[1] > b[0])) return;
  // The corner lowest on screen: its three edges rise away from it, so labels beside them do not
  // cover the cloud (vtkCubeAxesActor chose its edges from the view in the same spirit).
  int lowest = 0;
  double lowestY = HUGE_VAL;
  for (int c = 0; c < 8; ++c) {
    renderer->SetWorldPoint(b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)], 1.0);
    renderer->WorldToDisplay();
    const double y = renderer->GetDisplayPoint()[1];
    if (y < lowestY) lowestY = y, lowest = c;
  }
  if (lowest == d_->corner) return;
  d_->corner = lowest;
  placeLabels();
}

// The three labelled edges meet at the chosen corner. Each end label sits a little beyond its end
// along its own edge, so the three labels at the corner point three ways instead of piling up;
// each title sits off the middle of its edge, away from the box.
void BoxAxes::placeLabels() {
  const Bounds& b = d_->bounds;
  const bool visible = b[1] > b[0] && b[3] > b[2] && b[5] > b[4];
  d_->box->SetVisibility(visible);
  const double gap = kLabelGap * std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4]});
  double corner[3], outward[3];  // outward: -1 where the corner is at a minimum, +1 at a maximum
  for (int a = 0; a < 3; ++a) {
    const int high = (d_->corner >> a) & 1;
    corner[a] = b[2 * a + high];
    outward[a] = high ? 1.0 : -1.0;
  }
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    const double lo = b[2 * ua], hi = b[2 * ua + 1];
    const int decimals = decimalsFor(hi - lo);
    for (int end = 0; end < 2; ++end) {
      double p[3] = {corner[0], corner[1], corner[2]};
      p[a] = end == 0 ? lo - gap : hi + gap;
      auto& label = d_->ends[ua][static_cast<std::size_t>(end)];
      label->SetInput(formatValue(end == 0 ? lo : hi, decimals).c_str());
      label->GetPositionCoordinate()->SetValue(p);
      label->SetVisibility(visible);
    }
    double middle[3];
    for (int k = 0; k < 3; ++k) middle[k] = corner[k] + outward[k] * gap;
    middle[a] = (lo + hi) / 2;
    d_->titles[ua]->GetPositionCoordinate()->SetValue(middle);
    d_->titles[ua]->SetVisibility(visible);
  }
}

}  // namespace magcal::ui
