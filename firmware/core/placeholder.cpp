// Placeholder so the library has a translation unit until the controller lands.
namespace runbot::core {
int core_placeholder() { return 0; }
}
