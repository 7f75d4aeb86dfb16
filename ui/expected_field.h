#pragma once
// The expected field at the site (core/io/expected_field.h), under the ui namespace.
#include "core/io/expected_field.h"

namespace magcal::ui {

using io::ExpectedField;

}  // namespace magcal::ui
