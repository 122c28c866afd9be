// Linked into relievo-view and the tests that drive the GL driver in-process, in sanitizer builds only.
// The OpenGL stack (GLFW, libGL, Mesa's driver and the LLVM it uses) unloads its libraries with dlclose
// before the process exits, so the leak checker, which runs at exit, can no longer name the library of an
// allocation it still holds, and no suppression can match it. Keeping every library loaded lets
// tools/sanitize.d/lsan.supp name them; Relievo's own code never calls dlclose.
extern "C" int dlclose(void*) {
  return 0;
}
