// The render module's golden comparison (tests/render/support_golden.*), compiled into the ui
// tests as well, so that both suites judge pixels by the very same rule.
#include "render/support_golden.cpp"
