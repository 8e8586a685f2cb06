package volvis.volume;

/** The heap cannot hold a structure that was about to be allocated; checked before allocating. */
public class NotEnoughMemoryException extends RuntimeException {
    public NotEnoughMemoryException(String message) {
        super(message);
    }
}
