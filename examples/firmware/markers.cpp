// The two marker functions that delimit an instruction-count window (measure.hpp). They
// do nothing; QEMU's plugin recognises their entry addresses. noipa keeps every call.
extern "C" {
__attribute__((noipa, used)) void pardyn_fw_window_begin(int id) { (void)id; }
__attribute__((noipa, used)) void pardyn_fw_window_end(int id) { (void)id; }
}
