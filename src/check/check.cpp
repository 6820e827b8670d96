#include "armlint/check.hpp"

#include <algorithm>

#include "check/chunked_stream.hpp"
#include "check/reader_flags.hpp"
#include "check/walker.hpp"

namespace armlint {

CheckResult check_source(Source& source, const CheckOptions& options) {
    detail::ChunkedStream stream(source, options.chunk_size);
    detail::Walker walker(stream, options);
    rapidjson::Reader reader;
    rapidjson::ParseResult parsed = reader.Parse<detail::kReaderFlags>(stream, walker);
    walker.finish(!parsed.IsError(), static_cast<int>(parsed.Code()), parsed.Offset());
    return walker.take_result();
}

}  // namespace armlint
