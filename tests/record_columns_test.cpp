// columnsOfFour (accel/record_columns.h) must move four records' first six fields into columns
// bit for bit, whatever the records' alignment: the blob's terms are packed through it.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "accel/record_columns.h"

namespace raycast {
namespace {

TEST(RecordColumns, ColumnsHoldTheFirstSixFieldsOfEachRecordBitForBit) {
    std::mt19937_64 rng(3);
    std::vector<double> buffer(8 * 4 + 8);
    for (int trial = 0; trial < 200; ++trial) {
        for (double& v : buffer) v = std::bit_cast<double>(rng() & 0xffefffffffffffffull);  // any finite bits
        const double* records = buffer.data() + trial % 8;  // every 8-byte offset against 32-byte alignment
        Double4 columns[6];
        columnsOfFour(records, columns);
        for (int field = 0; field < 6; ++field)
            for (int record = 0; record < 4; ++record)
                ASSERT_EQ(std::bit_cast<std::uint64_t>(columns[field][record]),
                          std::bit_cast<std::uint64_t>(records[8 * record + field]))
                    << "trial " << trial << " field " << field << " record " << record;
    }
}

}  // namespace
}  // namespace raycast
