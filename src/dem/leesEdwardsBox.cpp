#include "leesEdwardsBox.hpp"

namespace dem {

void LeesEdwardsBox::wrapOffset()
{
    offset -= length.x * std::floor(offset / length.x);
    if (offset >= length.x) offset -= length.x;
}

} // namespace dem
