// Parameters <-> model payload, with name and shape checks on reading.
#include <cmath>
#include <string>
#include <vector>

#include "strata/nn/parameter_io.hpp"

namespace strata::nn {

void write_parameters(BinaryWriter* writer, const ParameterList<float>& parameters) {
  writer->u64(parameters.size());
  for (const Parameter<float>* parameter : parameters) {
    writer->str(parameter->name);
    writer->u64(static_cast<std::uint64_t>(parameter->value.rows()));
    writer->u64(static_cast<std::uint64_t>(parameter->value.cols()));
    writer->f32s(std::vector<float>(parameter->value.data(),
                                    parameter->value.data() + parameter->value.size()));
  }
}

void check_layer_sizes_fit(const BinaryReader& reader, std::uint64_t members,
                           const std::vector<LayerPair>& pairs) {
  // Every product is bounded (sizes are at most 2^24, members at most 64): no overflow.
  const std::uint64_t available = reader.remaining();
  std::uint64_t needed = 0;
  for (const LayerPair& pair : pairs) {
    const std::uint64_t bytes = pair.rows * pair.cols * 4 * members;
    needed += bytes;
    if (bytes > available || needed > available) {
      throw ModelFileError(
          "layer sizes " + std::string(pair.rows_field) + " = " + std::to_string(pair.rows) +
          " and " + pair.cols_field + " = " + std::to_string(pair.cols) + " need " +
          std::to_string(needed) + " bytes of float32 weights (" + std::to_string(members) +
          " member(s)), but only " + std::to_string(available) +
          " bytes follow in the file (expected sizes whose weights the file holds)");
    }
  }
}

void read_parameters(BinaryReader* reader, const ParameterList<float>& parameters) {
  const std::uint64_t count = reader->u64();
  if (count != parameters.size()) {
    throw ModelFileError("model has " + std::to_string(count) + " parameter tensors, expected " +
                         std::to_string(parameters.size()));
  }
  for (Parameter<float>* parameter : parameters) {
    const std::string name = reader->str();
    const std::uint64_t rows = reader->u64();
    const std::uint64_t cols = reader->u64();
    if (name != parameter->name) {
      throw ModelFileError("model parameter '" + name + "' found where '" + parameter->name +
                           "' was expected");
    }
    if (rows != static_cast<std::uint64_t>(parameter->value.rows()) ||
        cols != static_cast<std::uint64_t>(parameter->value.cols())) {
      throw ModelFileError("model parameter '" + name + "' is " + std::to_string(rows) + "x" +
                           std::to_string(cols) + ", expected " +
                           std::to_string(parameter->value.rows()) + "x" +
                           std::to_string(parameter->value.cols()));
    }
    const std::vector<float> values = reader->f32s();
    if (values.size() != rows * cols) {
      throw ModelFileError("model parameter '" + name + "' has " + std::to_string(values.size()) +
                           " values, expected " + std::to_string(rows * cols));
    }
    // Trained weights are small; huge finite ones overflow the logits to inf and the
    // probabilities to NaN (found by fuzz_model_single_rnn), so they are refused here.
    constexpr float kLargestPlausibleWeight = 1e4F;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i]) || std::abs(values[i]) > kLargestPlausibleWeight) {
        throw ModelFileError("model parameter '" + name + "' holds " + std::to_string(values[i]) +
                             " at index " + std::to_string(i) +
                             " (expected finite weights of magnitude at most 1e4)");
      }
    }
    std::copy(values.begin(), values.end(), parameter->value.data());
  }
}

}  // namespace strata::nn
