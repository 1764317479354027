#include "leesEdwardsBox.hpp"

namespace dem {

void LeesEdwardsBox::advance(double dt)
{
    offset += faceVelocity() * dt;
    offset -= length.x * std::floor(offset / length.x);
    if (offset >= length.x) offset -= length.x;
}

} // namespace dem
