#pragma once
/// @file
/// Symbol visibility for the SDK and the runtime (built with -fvisibility=hidden).
#define STRATA_EXPORT __attribute__((visibility("default")))
