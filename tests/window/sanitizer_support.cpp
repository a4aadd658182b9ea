// LeakSanitizer off for the window tests only: Mesa's llvmpipe leaks 112 bytes per GL context that
// has drawn with the fixed-function pipeline (ten lines of C with glfwCreateWindow, glBegin/glEnd
// and glfwTerminate show it), inside a driver that is unloaded before the leak report can name it.
// The presenter's own code is leak-checked through ImagePresenter and StereoPacking in test_present.
extern "C" const char* __lsan_default_options() { return "detect_leaks=0"; }
