// The live part of a class, loaded with Yjs once the session is there: the relay link, a
// student's copies of the room's documents (the lecture's stage and ink, taken into the
// student's own session while they follow), and the class poll.
import * as Y from 'yjs';
import { showPosition, type Session } from '../deck/session';
import { DECK_VERSION } from '../deck/deck-version';
import { LECTURE_ORIGIN, parsePosition, parseSlideId, STAGE, type Position } from '../shared/stage';
import { encodeStudentMessage, type CountMessage } from '../shared/class-protocol.js';
import { studentId, type ClassRole } from './config';
import { ClassLink, type LinkStatus } from './relay';
import { PollController } from './poll';
import type { ClassContext } from './controller';

export interface LiveHooks extends ClassContext {
  /** Student: whether they follow the lecture now. */
  following(): boolean;
  onStatus(s: LinkStatus): void;
  onCount(c: CountMessage): void;
  /** Student: the lecture's stage changed (the browse bar says where it is). */
  onStage(): void;
  /** A poll opened, closed or changed. */
  onPoll(): void;
}

export class LiveClass {
  /** True while the lecture's position is being shown (those moves are not the student's own). */
  applying = false;
  /** The scene state last taken from the lecture: a scene writing it back is not a move of the student's. */
  followedQuery: string | null = null;
  private readonly link: ClassLink;
  readonly poll: PollController;
  /** Student: the class's copies of the room's stage and ink. */
  private readonly classStage: Y.Doc | null;
  private readonly classInk: Y.Doc | null;
  private readonly offs: (() => void)[] = [];

  constructor(
    role: NonNullable<ClassRole>,
    private readonly session: Session,
    private readonly hooks: LiveHooks,
  ) {
    const student = role.role === 'student';
    this.classStage = student ? new Y.Doc() : null;
    this.classInk = student ? new Y.Doc() : null;
    this.link = new ClassLink({
      relay: student ? role.relay : role.cls.relay,
      room: student ? role.room : role.cls.room,
      who: student ? { role: 'student', id: studentId(role.room) } : { role: 'presenter', secret: role.cls.secret },
      stage: this.classStage ?? session.stageDoc,
      ink: this.classInk ?? session.inkDoc,
      awareness: session.provider.awareness,
    });
    this.offs.push(
      this.link.onStatusChange((s) => hooks.onStatus(s)),
      this.link.onCount((c) => hooks.onCount(c)),
    );
    this.poll = new PollController({
      deck: hooks.deck,
      actions: hooks.actions,
      link: this.link,
      stage: (this.classStage ?? session.stageDoc).getMap('stage'),
      student,
      presenterWindow: hooks.presenterWindow,
      onChange: () => hooks.onPoll(),
    });
    if (student) this.followLecture();
    // The presenter's window says where the lecture is once the relay's copy is in (see Session.restate).
    else this.offs.push(this.link.onSynced(() => session.restate()));
  }

  get status(): LinkStatus {
    return this.link.status;
  }

  /** Student: where the lecture is, if the relay has said. */
  lecturePosition(): Position | null {
    return this.classStage ? parsePosition(this.classStage.getMap('stage').get(STAGE.position)) : null;
  }

  /** Student: tells the relay whether they follow (the presenter's count of followers). */
  tellFollow(): void {
    if (this.classStage) this.link.send(encodeStudentMessage({ t: 'follow', on: this.hooks.following() }));
  }

  /** Student: shows what the lecture shows — slide, step, scene state, focus, black screen. */
  applyStage(): void {
    const stage = this.classStage?.getMap('stage');
    if (!stage) return;
    const { deck, hash } = this.hooks;
    const p = parsePosition(stage.get(STAGE.position));
    this.applying = true;
    try {
      if (p && p.v === DECK_VERSION) {
        this.followedQuery = p.q;
        showPosition(deck, hash, p);
      }
      const local = this.session.stage;
      const focus = parseSlideId(stage.get(STAGE.focus)) ?? '';
      const black = stage.get(STAGE.black) === true;
      // Not a local change: the focus and blackout controllers follow it as they do another window's.
      Y.transact(
        this.session.stageDoc,
        () => {
          if ((local.get(STAGE.focus) ?? '') !== focus) local.set(STAGE.focus, focus);
          if ((local.get(STAGE.black) === true) !== black) local.set(STAGE.black, black);
        },
        LECTURE_ORIGIN,
        false,
      );
    } finally {
      this.applying = false;
    }
  }

  /** Student: the lecture's stage is shown as it changes (while following); its strokes are drawn always. */
  private followLecture(): void {
    const stage = this.classStage!.getMap('stage');
    const ink = this.classInk!;
    const onStage = () => {
      if (this.hooks.following()) this.applyStage();
      this.hooks.onStage();
    };
    stage.observe(onStage);
    const onInk = (update: Uint8Array) => Y.applyUpdate(this.session.inkDoc, update, LECTURE_ORIGIN);
    ink.on('update', onInk);
    this.offs.push(
      () => stage.unobserve(onStage),
      () => ink.off('update', onInk),
      this.link.onSynced(() => {
        this.tellFollow();
        onStage();
      }),
    );
  }

  destroy(): void {
    for (const off of this.offs) off();
    this.poll.destroy();
    this.link.destroy();
    this.classStage?.destroy();
    this.classInk?.destroy();
  }
}
