// Placeholder so the library has a translation unit until the codec lands.
namespace runbot::protocol {
int protocol_placeholder() { return 0; }
}
