package volvis.render;

import java.util.Arrays;
import java.util.Iterator;
import java.util.Locale;
import volvis.tf.DefaultTransferFunctions;
import volvis.tf.TransferFunction;
import volvis.volume.Volume;

/**
 * The colour maps of the modes that show one value per ray ({@link ModeDefinition.Colouring#COLOUR_MAP}:
 * the slicer, MIP, MinIP, the average). A value v is placed in the volume's range by
 * t = (v − lo) / (hi − lo) ({@link #window}) and coloured by linear interpolation in sRGB between the
 * map's control points, evenly spaced over t in [0, 1]; {@link #TRANSFER_FUNCTION} instead takes the 1D
 * transfer function's colour at v.
 *
 * <p>Sources of the tables (their numbers; the tables are laid out here):
 * <ul>
 *   <li>viridis and magma: van der Walt and Smith's maps as published with matplotlib 2.0 (256 sRGB
 *       entries each, CC0); every fifth entry is kept, 0, 5, ..., 255, and linear interpolation between
 *       them stays within 0.7 of an 8-bit level of all 256.</li>
 *   <li>cool-warm: ParaView's default map "Cool to Warm" (Moreland 2009, "Diverging Color Maps for
 *       Scientific Visualization"): ParaView's control points (59, 76, 192)/255 at 0, 0.865003 grey at
 *       0.5 and (180, 4, 38)/255 at 1, interpolated in Moreland's Msh space (his section 5, the hue spun
 *       near the unsaturated middle) and tabulated here at 33 points, as Moreland publishes it; the
 *       table matches his 33-entry one within one 8-bit level.</li>
 *   <li>grey: black to white.</li>
 * </ul>
 */
public enum ColourMap {
    GREY("grey", "Grey", new float[] {0, 0, 0, 1, 1, 1}),
    VIRIDIS("viridis", "Viridis", Tables.VIRIDIS),
    MAGMA("magma", "Magma", Tables.MAGMA),
    COOL_WARM("cool-warm", "Cool to warm", Tables.COOL_WARM),
    /** The 1D transfer function's colours (the slicer weights them by its opacity). */
    TRANSFER_FUNCTION("tf", "Transfer function colours", null);

    private final String label;
    private final String displayName;
    /** r, g, b per control point; null for {@link #TRANSFER_FUNCTION}. */
    private final float[] red;
    private final float[] green;
    private final float[] blue;

    ColourMap(String label, String displayName, float[] rgb) {
        this.label = label;
        this.displayName = displayName;
        if (rgb == null) {
            red = null;
            green = null;
            blue = null;
        } else {
            int n = rgb.length / 3;
            red = new float[n];
            green = new float[n];
            blue = new float[n];
            for (int i = 0; i < n; i++) {
                red[i] = rgb[3 * i];
                green[i] = rgb[3 * i + 1];
                blue[i] = rgb[3 * i + 2];
            }
        }
    }

    /** The command line's name. */
    public String label() {
        return label;
    }

    public String displayName() {
        return displayName;
    }

    /** True for the maps of fixed colours (all but {@link #TRANSFER_FUNCTION}). */
    public boolean tabulated() {
        return red != null;
    }

    /**
     * True if a colour legend is drawn by default with this map: the fixed maps other than grey, whose
     * colours say nothing by themselves (a grey image, as before colour maps, stays plain).
     */
    public boolean legendByDefault() {
        return tabulated() && this != GREY;
    }

    /** The map's colour at t (clamped to [0, 1]) as opaque ARGB; a fixed map only. Allocates nothing. */
    public int argb(float t) {
        float u = t > 0f ? (t < 1f ? t : 1f) : 0f;
        float x = u * (red.length - 1);
        int i = Math.min((int) x, red.length - 2);
        float f = x - i;
        return Pixels.argb(red[i] + f * (red[i + 1] - red[i]), green[i] + f * (green[i + 1] - green[i]),
                blue[i] + f * (blue[i + 1] - blue[i]));
    }

    /** The map's colour at t in [0, 1] as {r, g, b} in [0, 1], unquantised; a fixed map only. */
    public double[] rgb(double t) {
        double u = Math.max(0, Math.min(1, t));
        double x = u * (red.length - 1);
        int i = Math.min((int) x, red.length - 2);
        double f = x - i;
        return new double[] {red[i] + f * (red[i + 1] - red[i]), green[i] + f * (green[i + 1] - green[i]),
            blue[i] + f * (blue[i + 1] - blue[i])};
    }

    /**
     * The values a frame with settings {@code s} maps onto [0, 1]: the settings' {@link ColourWindow} if they give one;
     * otherwise, for the slicer, the volume's values of interest ({@link DefaultTransferFunctions#interestingRange}, the
     * percentiles its 1D default ramps over: a CT's padding and air below, its few brightest voxels above), as 3D
     * Slicer's automatic window does, so that a scan's tissue is not a few grey levels of a range its metal sets; for the
     * other modes, whose values are extremes or means along rays, the volume's whole range ({@link #window(Volume)}).
     */
    public static float[] window(Volume v, RenderSettings s) {
        ColourWindow w = s.window();
        if (!w.automatic()) {
            float lo = (float) w.lo();
            float hi = (float) w.hi();
            // two values a float cannot tell apart still make a window (a step at lo)
            return new float[] {lo, hi > lo ? hi : Math.nextUp(lo)};
        }
        if (s.mode() == RenderMode.SLICER && v.max() > v.min()) {
            double[] r = DefaultTransferFunctions.interestingRange(v.histogram());
            float lo = (float) r[0];
            float hi = (float) r[1];
            if (hi > lo) {
                return new float[] {lo, hi};
            }
        }
        return window(v);
    }

    /**
     * The value range the colour-mapped modes map onto [0, 1] without a window of their own: the volume's [min, max], or [min − 1, max]
     * (or an ulp below min, where 1 is less than its ulp) for a constant volume, so that its value shows as the top of the map (every voxel is the maximum)
     * rather than as the bottom of an empty range.
     */
    public static float[] window(Volume v) {
        float lo = v.min();
        float hi = v.max();
        // at least one ulp below: from 2^24 on, lo − 1 rounds back to lo, and an empty window maps to NaN
        return new float[] {hi > lo ? lo : Math.min(lo - 1, Math.nextDown(lo)), hi};
    }

    /**
     * {@code n} colours (opaque ARGB) of this map evenly spaced over {@code v}'s {@link #window(Volume)}, lowest
     * first: what a legend shows. For {@link #TRANSFER_FUNCTION}, the colours of {@code tf}.
     */
    public int[] legendColours(int n, Volume v, TransferFunction tf) {
        return legendColours(n, window(v), tf);
    }

    /** As {@link #legendColours(int, Volume, TransferFunction)}, over window {@code w} ({lo, hi}). */
    public int[] legendColours(int n, float[] w, TransferFunction tf) {
        int[] out = new int[n];
        TransferFunction.Table table = tabulated() ? null : tf.table();
        for (int i = 0; i < n; i++) {
            float t = n > 1 ? i / (float) (n - 1) : 0.5f;
            if (table != null) {
                int e = table.index(w[0] + t * (w[1] - w[0]));
                out[i] = Pixels.argb(table.r[e], table.g[e], table.b[e]);
            } else {
                out[i] = argb(t);
            }
        }
        return out;
    }

    /** The map of command-line name {@code s}, in any case; refuses an unknown name, listing the known ones. */
    public static ColourMap fromLabel(String s) {
        String want = s.trim().toLowerCase(Locale.ROOT);
        for (ColourMap m : values()) {
            if (m.label.equals(want)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown colour map '" + s + "' (" + String.join(", ", Labels.list()) + ")");
    }

    /** The names of all maps, for picocli's {@code ${COMPLETION-CANDIDATES}} in help texts. */
    public static final class Labels implements Iterable<String> {
        static java.util.List<String> list() {
            return Arrays.stream(values()).map(ColourMap::label).toList();
        }

        @Override
        public Iterator<String> iterator() {
            return list().iterator();
        }
    }

    /** The control points, r, g, b each, evenly spaced over [0, 1]. */
    private static final class Tables {
        static final float[] VIRIDIS = {
            0.267004f, 0.004874f, 0.329415f, 0.273809f, 0.031497f, 0.358853f, 0.278791f, 0.062145f, 0.386592f,
            0.281924f, 0.089666f, 0.412415f, 0.283197f, 0.115680f, 0.436115f, 0.282623f, 0.140926f, 0.457517f,
            0.280255f, 0.165693f, 0.476498f, 0.276194f, 0.190074f, 0.493001f, 0.270595f, 0.214069f, 0.507052f,
            0.263663f, 0.237631f, 0.518762f, 0.255645f, 0.260703f, 0.528312f, 0.246811f, 0.283237f, 0.535941f,
            0.237441f, 0.305202f, 0.541921f, 0.227802f, 0.326594f, 0.546532f, 0.218130f, 0.347432f, 0.550038f,
            0.208623f, 0.367752f, 0.552675f, 0.199430f, 0.387607f, 0.554642f, 0.190631f, 0.407061f, 0.556089f,
            0.182256f, 0.426184f, 0.557120f, 0.174274f, 0.445044f, 0.557792f, 0.166617f, 0.463708f, 0.558119f,
            0.159194f, 0.482237f, 0.558073f, 0.151918f, 0.500685f, 0.557587f, 0.144759f, 0.519093f, 0.556572f,
            0.137770f, 0.537492f, 0.554906f, 0.131172f, 0.555899f, 0.552459f, 0.125394f, 0.574318f, 0.549086f,
            0.121148f, 0.592739f, 0.544641f, 0.119423f, 0.611141f, 0.538982f, 0.121380f, 0.629492f, 0.531973f,
            0.128087f, 0.647749f, 0.523491f, 0.140210f, 0.665859f, 0.513427f, 0.157851f, 0.683765f, 0.501686f,
            0.180653f, 0.701402f, 0.488189f, 0.208030f, 0.718701f, 0.472873f, 0.239374f, 0.735588f, 0.455688f,
            0.274149f, 0.751988f, 0.436601f, 0.311925f, 0.767822f, 0.415586f, 0.352360f, 0.783011f, 0.392636f,
            0.395174f, 0.797475f, 0.367757f, 0.440137f, 0.811138f, 0.340967f, 0.487026f, 0.823929f, 0.312321f,
            0.535621f, 0.835785f, 0.281908f, 0.585678f, 0.846661f, 0.249897f, 0.636902f, 0.856542f, 0.216620f,
            0.688944f, 0.865448f, 0.182725f, 0.741388f, 0.873449f, 0.149561f, 0.793760f, 0.880678f, 0.120005f,
            0.845561f, 0.887322f, 0.099702f, 0.896320f, 0.893616f, 0.096335f, 0.945636f, 0.899815f, 0.112838f,
            0.993248f, 0.906157f, 0.143936f
        };
        static final float[] MAGMA = {
            0.001462f, 0.000466f, 0.013866f, 0.007588f, 0.006356f, 0.044973f, 0.018815f, 0.016026f, 0.084584f,
            0.035520f, 0.028397f, 0.125209f, 0.056615f, 0.042160f, 0.167446f, 0.078815f, 0.054184f, 0.211667f,
            0.102815f, 0.063010f, 0.257854f, 0.129380f, 0.067935f, 0.305443f, 0.159018f, 0.068354f, 0.352688f,
            0.191460f, 0.064818f, 0.396152f, 0.225302f, 0.060445f, 0.431742f, 0.258857f, 0.059706f, 0.457710f,
            0.291366f, 0.064553f, 0.475462f, 0.322899f, 0.073782f, 0.487408f, 0.353773f, 0.085373f, 0.495501f,
            0.384299f, 0.097855f, 0.501002f, 0.414709f, 0.110431f, 0.504662f, 0.445163f, 0.122724f, 0.506901f,
            0.475780f, 0.134577f, 0.507921f, 0.506629f, 0.145958f, 0.507806f, 0.537755f, 0.156894f, 0.506551f,
            0.569172f, 0.167454f, 0.504105f, 0.600868f, 0.177743f, 0.500394f, 0.632805f, 0.187893f, 0.495332f,
            0.664915f, 0.198075f, 0.488836f, 0.697098f, 0.208501f, 0.480835f, 0.729216f, 0.219437f, 0.471279f,
            0.761077f, 0.231214f, 0.460162f, 0.792427f, 0.244242f, 0.447543f, 0.822926f, 0.259016f, 0.433573f,
            0.852126f, 0.276106f, 0.418573f, 0.879464f, 0.296125f, 0.403118f, 0.904281f, 0.319610f, 0.388137f,
            0.925937f, 0.346844f, 0.374959f, 0.944006f, 0.377643f, 0.365136f, 0.958464f, 0.411324f, 0.360014f,
            0.969680f, 0.446936f, 0.360311f, 0.978210f, 0.483612f, 0.366025f, 0.984622f, 0.520713f, 0.376698f,
            0.989363f, 0.557873f, 0.391671f, 0.992785f, 0.594891f, 0.410283f, 0.995122f, 0.631696f, 0.431951f,
            0.996580f, 0.668256f, 0.456192f, 0.997254f, 0.704611f, 0.482635f, 0.997285f, 0.740772f, 0.510983f,
            0.996727f, 0.776795f, 0.541039f, 0.995680f, 0.812706f, 0.572645f, 0.994222f, 0.848540f, 0.605696f,
            0.992440f, 0.884330f, 0.640099f, 0.990570f, 0.920049f, 0.675675f, 0.988717f, 0.955742f, 0.712242f,
            0.987053f, 0.991438f, 0.749504f
        };
        static final float[] COOL_WARM = {
            0.231373f, 0.298039f, 0.752941f, 0.267655f, 0.352471f, 0.800797f, 0.305122f, 0.405963f, 0.844360f,
            0.343899f, 0.458235f, 0.883199f, 0.383959f, 0.508946f, 0.916930f, 0.425178f, 0.557724f, 0.945229f,
            0.467349f, 0.604187f, 0.967827f, 0.510203f, 0.647953f, 0.984519f, 0.553418f, 0.688649f, 0.995158f,
            0.596636f, 0.725914f, 0.999664f, 0.639471f, 0.759409f, 0.998018f, 0.681516f, 0.788816f, 0.990260f,
            0.722358f, 0.813842f, 0.976495f, 0.761577f, 0.834228f, 0.956880f, 0.798759f, 0.849743f, 0.931630f,
            0.833495f, 0.860193f, 0.901008f, 0.865003f, 0.865003f, 0.865003f, 0.897879f, 0.848991f, 0.820873f,
            0.924301f, 0.827484f, 0.774545f, 0.944710f, 0.801068f, 0.726798f, 0.959151f, 0.769947f, 0.678075f,
            0.967671f, 0.734346f, 0.628803f, 0.970331f, 0.694508f, 0.579391f, 0.967213f, 0.650686f, 0.530222f,
            0.958419f, 0.603123f, 0.481658f, 0.944081f, 0.552042f, 0.434029f, 0.924361f, 0.497602f, 0.387642f,
            0.899448f, 0.439848f, 0.342772f, 0.869567f, 0.378589f, 0.299667f, 0.834970f, 0.313132f, 0.258550f,
            0.795942f, 0.241518f, 0.219618f, 0.752797f, 0.157458f, 0.183051f, 0.705882f, 0.015686f, 0.149020f
        };
    }
}
