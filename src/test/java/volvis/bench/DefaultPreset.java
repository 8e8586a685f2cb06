package volvis.bench;

import java.nio.file.Path;
import volvis.io.Dataset;
import volvis.io.LoadProgress;
import volvis.io.PresetIO;
import volvis.io.VolumeIO;
import volvis.tf.TransferFunction;
import volvis.volume.Volume;

/**
 * Not a test: writes the 1D transfer function that the window and the command line start a volume with
 * (the data's default, {@link TransferFunction#defaultFor}) as a ParaView preset, so that
 * {@code tools/vtk_side_by_side.sh} can give VTK's ray caster the same function. The window's default is
 * far more translucent than the bench presets, and it is what a user sees first.
 *
 * <pre>
 * mvn -q -B -o package -DskipTests &amp;&amp; mvn -q -B -o test-compile
 * java -cp target/classes:target/test-classes:$(ls target/lib/*.jar | tr '\n' :) volvis.bench.DefaultPreset VOLUME OUT.json
 * </pre>
 */
public final class DefaultPreset {
    private DefaultPreset() {
    }

    public static void main(String[] args) throws Exception {
        if (args.length != 2) {
            System.err.println("usage: DefaultPreset VOLUME OUT.json");
            System.exit(2);
        }
        Dataset d = VolumeIO.open(Path.of(args[0]));
        Volume v = d.read(d.defaultField(), 0, LoadProgress.NONE);
        PresetIO.write1D(TransferFunction.defaultFor(v), "default of " + Path.of(args[0]).getFileName(), Path.of(args[1]));
        System.out.println("wrote " + args[1]);
    }
}
