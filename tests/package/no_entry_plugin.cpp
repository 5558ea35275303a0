// A shared library without skyweave's entry points: loadable, but not a mission plug-in.
extern "C" int some_other_library_function() { return 42; }
