#pragma once
// The vendor-neutral DDS contract (cf. ros2 rmw): plain C++ structs in, plain structs out.
// Generated IDL types never leave the backends (cosim_runtime/src/fastdds, .../cyclone).
//
// Threading rule: a reader's callback runs on a DDS thread of the vendor, possibly
// concurrently with other readers' callbacks. It must not throw (backends catch, log and drop)
// and should return quickly. Writers may be called from any thread, including from callbacks.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "cosim/types/ping.hpp"
#include "cosim/types/protocol_types.hpp"
#include "cosim/types/sample_header.hpp"
#include "cosim/types/wire_types.hpp"

namespace cosim {

// `inproc` is no DDS: the Transports of one process on one (domain, partition) reach each other
// through memory (`cosim run --inproc`), with the semantics of the DDS backends.
enum class Vendor { fast, cyclone, inproc };

const char* to_string(Vendor v);
// "fast" | "cyclone" | "inproc"; throws std::invalid_argument
Vendor parse_vendor(const std::string& s);

// Every wire type, one entry each (cosim/types/wire_types.hpp). Data types travel as Stamped<T>.
#define COSIM_PROTOCOL_TYPE_ID(Plain, id) id,
#define COSIM_DATA_TYPE_ID(Plain, id, idl, FIELDS, kind, shape) id,
enum class TypeId : std::uint8_t {
  COSIM_PROTOCOL_TYPES(COSIM_PROTOCOL_TYPE_ID) COSIM_DATA_TYPES(COSIM_DATA_TYPE_ID)
};
#undef COSIM_DATA_TYPE_ID
#undef COSIM_PROTOCOL_TYPE_ID

template <class T>
struct TypeIdOf;

#define COSIM_TYPE_ID(Wire, id)                 \
  template <>                                   \
  struct TypeIdOf<Wire> {                       \
    static constexpr TypeId value = TypeId::id; \
  };
#define COSIM_PROTOCOL_TYPE_ID(Plain, id) COSIM_TYPE_ID(Plain, id)
#define COSIM_DATA_TYPE_ID(Plain, id, idl, FIELDS, kind, shape) COSIM_TYPE_ID(Stamped<Plain>, id)
COSIM_PROTOCOL_TYPES(COSIM_PROTOCOL_TYPE_ID)
COSIM_DATA_TYPES(COSIM_DATA_TYPE_ID)
#undef COSIM_DATA_TYPE_ID
#undef COSIM_PROTOCOL_TYPE_ID
#undef COSIM_TYPE_ID

// QoS is always RELIABLE. Durability and history depth vary per topic kind.
struct TopicQos {
  bool transient_local = false;
  std::int32_t depth = 32;  // KEEP_LAST depth for writer, reader and durability service
  // Liveliness lease of writers (AUTOMATIC kind); 0 = infinite. Readers are told when the
  // number of alive matched writers changes.
  std::chrono::milliseconds lease{0};
};

// A write that cannot be represented on the wire (string or sequence over its IDL bound).
class WireBoundError : public std::length_error {
 public:
  using std::length_error::length_error;
};

class RawWriter {
 public:
  virtual ~RawWriter() = default;
  // `plain` points to the plain type matching the writer's TypeId. Throws WireBoundError.
  virtual void write(const void* plain) = 0;
  virtual int matched_readers() const = 0;
};

class RawReader {
 public:
  virtual ~RawReader() = default;
  virtual int matched_writers() const = 0;
};

struct ReaderCallbacks {
  std::function<void(const void* plain)> on_sample;                 // required
  std::function<void(int alive_writers)> on_alive_writers_changed;  // optional
};

// DDS-Security (issue 14): the files of one identity, as made by `cosim pki init`
// (cosim/core/security_dir.hpp), given to the vendor's standard plugins: PKI-DH authentication,
// Permissions access control, AES-GCM-GMAC crypto. Absolute paths; all empty = security off.
struct SecurityFiles {
  std::string identity_ca;           // PEM, the CA that signed every identity
  std::string identity_certificate;  // PEM, this identity's certificate
  std::string private_key;           // PEM, its key
  std::string permissions_ca;        // PEM, the CA that signed the documents
  std::string governance;            // S/MIME-signed governance document
  std::string permissions;           // S/MIME-signed permissions of this identity
  bool enabled() const { return !identity_certificate.empty(); }
};

struct TransportOptions {
  std::string partition;     // one per run: two runs on one host never see each other
  std::uint32_t domain = 0;  // DDS domain id
  std::string config_file;   // vendor XML; empty = deploy default found next to the binaries
  SecurityFiles security;    // DDS-Security of this participant; off when empty
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual Vendor vendor() const = 0;
  virtual std::unique_ptr<RawWriter> create_writer(TypeId type, const std::string& topic,
                                                   const TopicQos& qos) = 0;
  virtual std::unique_ptr<RawReader> create_reader(TypeId type, const std::string& topic,
                                                   const TopicQos& qos, ReaderCallbacks cbs) = 0;
};

// Creates the backend for `vendor`. Throws std::runtime_error naming the vendor on failure.
std::unique_ptr<Transport> make_transport(Vendor vendor, const TransportOptions& options);

// Typed facades over the raw interface.
template <class T>
class Writer {
 public:
  Writer() = default;
  explicit Writer(std::unique_ptr<RawWriter> raw) : raw_(std::move(raw)) {}
  void write(const T& v) { raw_->write(&v); }
  int matched_readers() const { return raw_->matched_readers(); }
  explicit operator bool() const { return raw_ != nullptr; }

 private:
  std::unique_ptr<RawWriter> raw_;
};

template <class T>
class Reader {
 public:
  Reader() = default;
  explicit Reader(std::unique_ptr<RawReader> raw) : raw_(std::move(raw)) {}
  int matched_writers() const { return raw_->matched_writers(); }
  explicit operator bool() const { return raw_ != nullptr; }

 private:
  std::unique_ptr<RawReader> raw_;
};

template <class T>
Writer<T> make_writer(Transport& t, const std::string& topic, const TopicQos& qos) {
  return Writer<T>(t.create_writer(TypeIdOf<T>::value, topic, qos));
}

template <class T>
Reader<T> make_reader(Transport& t, const std::string& topic, const TopicQos& qos,
                      std::function<void(const T&)> on_sample,
                      std::function<void(int)> on_alive_writers_changed = {}) {
  ReaderCallbacks cbs;
  cbs.on_sample = [f = std::move(on_sample)](const void* p) { f(*static_cast<const T*>(p)); };
  cbs.on_alive_writers_changed = std::move(on_alive_writers_changed);
  return Reader<T>(t.create_reader(TypeIdOf<T>::value, topic, qos, std::move(cbs)));
}

}  // namespace cosim
