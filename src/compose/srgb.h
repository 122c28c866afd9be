// The sRGB transfer function and its 8-bit encoders live in core/srgb.h, below the canvas stage that
// writes sRGB layer images too; this header forwards to it.
#pragma once

#include "core/srgb.h"
