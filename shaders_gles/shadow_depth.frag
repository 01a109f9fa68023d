// Shadow-map depth pass: no colour, the depth buffer is the result.

void main() {
}
