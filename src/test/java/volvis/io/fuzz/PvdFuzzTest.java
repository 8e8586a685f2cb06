package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.io.VtiWriter;
import volvis.volume.DataType;

/**
 * ParaView collections ({@code .pvd}) through {@code VolumeIO.open}: the input is the .pvd; beside it
 * lie two small valid steps, {@code step0.vti} and {@code steps/step1.vti}, which the seeds name.
 */
class PvdFuzzTest {
    private static final byte[] STEP0 = VtiFuzzTest.small(VtiWriter.Encoding.APPENDED_RAW,
            VtiWriter.Compressor.NONE, false, ByteOrder.LITTLE_ENDIAN, DataType.SHORT);
    private static final byte[] STEP1 = VtiFuzzTest.small(VtiWriter.Encoding.BINARY,
            VtiWriter.Compressor.ZLIB, false, ByteOrder.LITTLE_ENDIAN, DataType.SHORT);

    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void pvd(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        FuzzSupport.write(dir.resolve("step0.vti"), STEP0);
        try {
            Files.createDirectories(dir.resolve("steps"));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        FuzzSupport.write(dir.resolve("steps/step1.vti"), STEP1);
        FuzzSupport.openAndReadAll(FuzzSupport.write(dir.resolve("input.pvd"), input), dir);
    }

    static Stream<byte[]> seeds() {
        List<byte[]> seeds = FuzzSupport.list();
        seeds.add(ascii("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                + "  <Collection>\n"
                + "    <DataSet timestep=\"0.5\" group=\"\" part=\"0\" file=\"step0.vti\"/>\n"
                + "    <DataSet timestep=\"1.5\" group=\"\" part=\"0\" file=\"steps/step1.vti\"/>\n"
                + "  </Collection>\n</VTKFile>\n"));
        seeds.add(ascii("<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"2\" file=\"steps/step1.vti\"/>"
                + "<DataSet timestep=\"1\" part=\"1\" file=\"step0.vti\"/><DataSet timestep=\"1\" file=\"step0.vti\"/>"
                + "</Collection></VTKFile>"));
        // the shared run's collection, its files renamed to the two small steps
        byte[] run = FuzzSupport.shared("series/impact-a.pvd");
        if (run != null) {
            String s = new String(run, java.nio.charset.StandardCharsets.ISO_8859_1)
                    .replaceAll("impact-a/pv_insitu_64x64x64_(14533|27312|39476)\\.vti", "step0.vti")
                    .replaceAll("impact-a/pv_insitu_64x64x64_\\d+\\.vti", "steps/step1.vti");
            seeds.add(ascii(s));
        }
        return seeds.stream();
    }
}
