// main() of the SystemC tools, in place of libsystemc's: SystemC 2.3.4 prints its copyright banner on stdout from
// sc_elab_and_sim(), before sc_main() runs (so even before --help is parsed), unless
// SYSTEMC_DISABLE_COPYRIGHT_MESSAGE is set. A tool's output is its own, so the variable is set here, before the
// kernel starts; child processes (stereo_dse's stereo_tb runs) inherit it.
#include <cstdlib>

#include <systemc>

int main(int argc, char* argv[]) {
  ::setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  return sc_core::sc_elab_and_sim(argc, argv);
}
