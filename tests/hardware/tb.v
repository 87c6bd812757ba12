// The exported modules against the library's values (fixed_expect):
// every c of cvals.hex in turn, q compared with expect.hex; prints the
// first mismatches and "mismatches K". Defines: DUT (the module), HAS_N,
// LUT and W (lut256's entry width), PIPE and LAT (the pipeline's latency).
`timescale 1ns / 1ns
module tb;
    localparam COUNT = 65540;
`ifndef LAT
    localparam LAT = 0;
`else
    localparam LAT = `LAT;
`endif
    reg [16:0] c;
    reg [12:0] n;
    wire [16:0] q;
    reg clk;
    reg [16:0] cv [0:COUNT - 1];
    reg [16:0] ex [0:COUNT - 1];
    reg [8 * 1024:1] dir;
`ifdef LUT
    wire [7:0] addr;
    reg [`W - 1:0] vmem [0:255];
    reg [`W:0] dmem [0:255];
`ifdef PIPE
    reg [`W - 1:0] value;
    reg [`W:0] delta;
    always @(posedge clk) begin
        value <= vmem[addr];
        delta <= dmem[addr];
    end
`else
    wire [`W - 1:0] value = vmem[addr];
    wire [`W:0] delta = dmem[addr];
`endif
`endif
    `DUT dut (
`ifdef PIPE
        .clk(clk),
`endif
`ifdef HAS_N
        .n(n),
`endif
`ifdef LUT
        .addr(addr), .value(value), .delta(delta),
`endif
        .c(c), .q(q));
    integer i, j, bad, nv;
    initial begin
        if (!$value$plusargs("dir=%s", dir)) begin
            $display("no +dir=DIR");
            $finish;
        end
        if (!$value$plusargs("n=%d", nv))
            nv = 1;
        n = nv[12:0];
        $readmemh({dir, "/cvals.hex"}, cv);
        $readmemh({dir, "/expect.hex"}, ex);
`ifdef LUT
        $readmemh({dir, "/value.hex"}, vmem);
        $readmemh({dir, "/delta.hex"}, dmem);
`endif
        bad = 0;
        clk = 0;
        for (i = 0; i < COUNT + LAT - (LAT > 0 ? 1 : 0); i = i + 1) begin
            if (i < COUNT)
                c = cv[i];
`ifdef PIPE
            #5 clk = 1;
            #5 clk = 0;
            j = i - LAT + 1;
`else
            #1;
            j = i;
`endif
            if (j >= 0 && j < COUNT && q !== ex[j]) begin
                if (bad < 10)
                    $display("c = %0d: q = %0d, the library gives %0d", cv[j], q, ex[j]);
                bad = bad + 1;
            end
        end
        $display("mismatches %0d", bad);
        $finish;
    end
endmodule
