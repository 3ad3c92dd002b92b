// `break label;` leaves the labeled loop from inside nested loops; an unlabeled break still leaves only the
// innermost one; a loop re-entered starts with its label's break cleared.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int visits = 0;
    outer:
    for (int i = 0; i < 10; ++i) {
        for (int j = 0; j < 10; ++j) {
            if (i * 10 + j == 23) break outer;
            visits++;
        }
    }
    outputBuffer[0] = visits;

    int found = -1;
    search: for (int a = 1; a < 20; ++a)
        for (int b = 1; b < 20; ++b)
            if (a * b == 91) { found = a * 100 + b; break search; }
    outputBuffer[1] = found;

    // The inner loop is labeled too: `break inner` is a plain break.
    int sum = 0;
    rows: for (int r = 0; r < 4; ++r) {
        cols: for (int c = 0; c < 4; ++c) {
            if (c > r) break cols;
            if (r == 3) break rows;
            sum += 10 * r + c;
        }
    }
    outputBuffer[2] = sum;

    // Entering the labeled loop again: each entry runs until its own break.
    int total = 0;
    for (int round = 0; round < 3; ++round) {
        scan: for (int k = 0; ; ++k) {
            for (int m = 0; m < 3; ++m) {
                if (k == round + 1) break scan;
                total += 1;
            }
        }
    }
    outputBuffer[3] = total;

    // A continue next to a labeled break keeps its meaning.
    int odd = 0;
    loop: for (int n = 0; n < 100; ++n) {
        if (n % 2 == 0) continue;
        for (int t = 0; t < 2; ++t)
            if (n > 9) break loop;
        odd += n;
    }
    outputBuffer[4] = odd;
}
